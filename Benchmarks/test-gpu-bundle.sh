#!/usr/bin/env bash
# ctest Bench.GPUBundle: builds the bundle and runs it at a tiny size with
# the system's VTK and our build tree hidden (a private mount namespace binds
# /dev/null over every /usr/lib/*/libvtk* file and an empty dir over the build's
# lib/), on the bundle's own Xvfb.  Asserts that every libvtk* the benchmark
# loads comes from the bundle, that all three mappers produce frame times
# and a picture (over 60% of the pixels lit; LOX post covers 70%),
# and that the archive is within 60 MiB.  Exit 77 (skipped) without
# permission for a mount namespace.
#
# usage: test-gpu-bundle.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
trap 'echo "test-gpu-bundle: failed at line $LINENO: $BASH_COMMAND" >&2' ERR
SRC=$1
BUILD=$2
WORK="$BUILD/Testing/gpu-bundle"
rm -rf "$WORK"
mkdir -p "$WORK"

if ! unshare -m sh -c 'mount --bind "$1" "$1"' _ "$WORK" 2>/dev/null; then
  echo "SKIP: no private mount namespace with bind mounts here (needs CAP_SYS_ADMIN)"
  exit 77
fi

bash "$SRC/scripts/gpu-bundle.sh" "$BUILD" "$WORK"
tar -C "$WORK" -xzf "$WORK/tetvolume-gpu-bundle.tar.gz" --transform 's,^tetvolume-gpu-bundle,unpacked,'
B="$WORK/unpacked"

# Inside the namespace: hide the system's VTK and the build tree, list
# what the loader opens, and run the benchmark through run.sh.
unshare -m bash -euo pipefail -c '
  B=$1; BUILD=$2; WORK=$3
  hidden=0
  for f in $(find /usr/lib/x86_64-linux-gnu -maxdepth 1 -type f -name "libvtk*"); do
    mount --bind /dev/null "$f"
    hidden=$((hidden + 1))
  done
  mkdir -p "$WORK/empty"
  mount --bind "$WORK/empty" "$BUILD/lib"
  echo "hidden: $hidden system libvtk* files and $BUILD/lib"
  LD_DEBUG=libs LD_LIBRARY_PATH="$B/lib" "$B/bin/TetVolumeGPUBench" --help \
    > /dev/null 2> "$WORK/ld-debug.txt" || true
  grep -o "calling init: .*" "$WORK/ld-debug.txt" | sed "s/calling init: //" | sort -u \
    > "$WORK/loaded.txt"
  vtk=$(grep -c "/libvtk" "$WORK/loaded.txt" || true)
  outside=$(grep "/libvtk" "$WORK/loaded.txt" | grep -v "^$B/lib/" || true)
  echo "libvtk* loaded: $vtk, outside the bundle: ${outside:-none}"
  [ "$vtk" -ge 10 ] && [ -z "$outside" ]
  "$B/run.sh" --window xvfb --out "$WORK/results" --sizes 64 --frames 2 --warmup 1 \
    --cameras oblique
' _ "$B" "$BUILD" "$WORK"

python3 - "$WORK/results/bench.json" "$WORK/tetvolume-gpu-bundle.tar.gz" <<'EOF'
import json, os, sys
r = json.load(open(sys.argv[1]))
rows = {row["mapper"]: row for row in r["rows"]}
assert set(rows) == {"raycast", "cellproj", "vtk-pt"}, rows.keys()
assert r["tets"] == 513375, r["tets"]
for name, row in rows.items():
    assert row["error"] is None, (name, row["error"])
    assert len(row["frame_ms"]) == 2 and row["median_ms"] > 0, (name, row)
    # LOX post covers 70% of the oblique view; an empty frame would be fast.
    assert row["lit_fraction"] > 0.6, (name, row["lit_fraction"])
    assert os.path.isfile(os.path.join(os.path.dirname(sys.argv[1]), row["image"])), row["image"]
for name in ("raycast", "cellproj"):
    assert rows[name]["gpu_mesh_bytes"] > 0 and rows[name]["tet_visits_first_camera"] > 0, name
assert r["gl_renderer"], "no GL renderer string"
bundle = os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[1]))) + "/unpacked/"
vtk = [p for p in r["loaded_libraries"] if "/libvtk" in p]
assert len(vtk) >= 10 and all(p.startswith(bundle) for p in vtk), vtk
size = os.path.getsize(sys.argv[2])
assert size <= 60 * 1048576, size
print("bundle %.1f MiB; %d libvtk* mapped, all from the bundle; GL %s; medians %s" % (
      size / 1048576.0, len(vtk), r["gl_renderer"],
      {k: round(v["median_ms"], 1) for k, v in rows.items()}))
EOF
