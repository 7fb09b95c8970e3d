#!/usr/bin/env bash
# Set-up for the ParaView plugin (idempotent; called by `make paraview`).
#
# Debian 12's ParaView 5.11 (paraview, paraview-dev) installs beside our
# VTK 9.1 SDK, but its Python half, python3-paraview, conflicts with
# python3-vtk9 (both ship dist-packages/vtkmodules), which libvtk9-dev needs;
# without it there is no pvpython, pvbatch cannot import paraview and
# find_package(ParaView) fails.  So python3-paraview is never installed
# here: it is unpacked into $PVROOT, and everything ParaView runs inside a
# private mount namespace where an overlay puts it over /usr, its
# vtkmodules hiding the system's (an opaque directory).  Nothing outside
# that namespace changes, so the VTK 9.1 build keeps working.  Where
# python3-paraview is installed (a machine with ParaView only), the wrapper
# runs commands as they are.
#
# Writes $OUT/pv-run: `pv-run CMD ARGS...` runs CMD in that namespace.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT="${1:-build-paraview}"
mkdir -p "$OUT"
OUT="$(cd "$OUT" && pwd)"
PVROOT="$OUT/python3-paraview"

SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }

missing=()
# x11-apps: xwd, for the GUI screenshot (Testing/ParaView/gui_screenshot.sh).
for p in paraview paraview-dev openmpi-bin xvfb xauth x11-apps; do
  installed "$p" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup-paraview: installing Debian packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  # --no-install-recommends keeps python3-paraview (a recommendation) out.
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
# Never leave the VTK 9.1 SDK removed (a python3-paraview installed by
# hand takes it away).
if ! installed python3-paraview; then
  for p in libvtk9-dev python3-vtk9; do
    installed "$p" || { echo "setup-paraview: $p is missing; run scripts/setup.sh" >&2; exit 1; }
  done
fi

if installed python3-paraview; then
  cat > "$OUT/pv-run" <<'WRAP'
#!/bin/sh
# python3-paraview is installed: nothing to put in place.
exec "$@"
WRAP
else
  version="$(dpkg-query -W -f='${Version}' paraview)"
  stamp="$PVROOT/.unpacked-$version"
  if [ ! -f "$stamp" ]; then
    echo "setup-paraview: unpacking python3-paraview $version into $PVROOT"
    rm -rf "$PVROOT" && mkdir -p "$PVROOT/deb"
    (cd "$PVROOT/deb" && apt-get download -q "python3-paraview=$version" 2>&1 | grep -v '^W: Download is performed unsandboxed' || true)
    deb="$(ls "$PVROOT"/deb/python3-paraview_*.deb)"
    dpkg-deb -x "$deb" "$PVROOT/root"
    # Opaque: the overlay shows ParaView's vtkmodules alone, never a mix
    # with the system's (a mix loads VTK 9.1's Python modules and crashes).
    /usr/bin/python3 -c 'import os, sys; os.setxattr(sys.argv[1], "trusted.overlay.opaque", b"y")' \
      "$PVROOT/root/usr/lib/python3/dist-packages/vtkmodules"
    touch "$stamp"
  fi
  cat > "$OUT/pv-run" <<WRAP
#!/bin/sh
# Runs a command with python3-paraview ($version) laid over /usr in a
# private mount namespace (see scripts/setup-paraview.sh).
[ \$# -gt 0 ] || { echo "usage: pv-run COMMAND [ARGS...]" >&2; exit 2; }
SUDO=""; [ "\$(id -u)" -eq 0 ] || SUDO="sudo"
exec \$SUDO unshare -m /bin/sh -c 'mount -t overlay tetvolume-pv -o lowerdir=$PVROOT/root/usr:/usr /usr && exec "\$@"' pv-run "\$@"
WRAP
fi
chmod +x "$OUT/pv-run"
