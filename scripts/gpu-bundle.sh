#!/usr/bin/env bash
# make gpu-bundle: a self-contained folder and .tar.gz (at most 60 MiB) that
# runs TetVolumeGPUBench on another x86-64 Linux machine (one with an NVIDIA
# GPU and its driver, no display, no VTK).  Carried: the benchmark, our module,
# every non-base shared library they need from this machine's Debian packages
# (VTK 9.1 included), Xvfb and its libraries, the XKB data, LOX post, run.sh.
# Not carried: glibc, libstdc++, libgcc (the target's) and the GL vendor
# libraries (the target's driver); see Benchmarks/bundle-README.md.
#
# usage: scripts/gpu-bundle.sh BUILD_DIR OUT_DIR
set -euo pipefail
trap 'echo "gpu-bundle: failed at line $LINENO: $BASH_COMMAND" >&2' ERR

BUILD=$(cd "${1:-build}" && pwd)
OUTDIR=$(mkdir -p "${2:-out}" && cd "${2:-out}" && pwd)
SRC=$(cd "$(dirname "$0")/.." && pwd)
NAME=tetvolume-gpu-bundle
B="$OUTDIR/$NAME"
LIMIT_MIB=60

die() { echo "gpu-bundle: $*" >&2; exit 1; }

BENCH="$BUILD/bin/TetVolumeGPUBench"
[ -x "$BENCH" ] || die "$BENCH not built (cmake --build $BUILD --target TetVolumeGPUBench)"
XVFB=$(command -v Xvfb) || die "Xvfb not installed (apt-get install xvfb)"
[ -d /usr/share/X11/xkb ] || die "/usr/share/X11/xkb missing (apt-get install xkb-data)"

rm -rf "$B" "$OUTDIR/$NAME.tar.gz"
mkdir -p "$B/bin" "$B/lib" "$B/lib/glvnd" "$B/share" "$B/data/lox-post" "$B/licenses"

# What is the target's, by soname.  Base system: glibc's libraries, the
# loader, libstdc++ and libgcc_s.  GL vendor libraries: the NVIDIA driver's
# (libGLX_nvidia, libEGL_nvidia, libnvidia-*) or Mesa's must match the
# target's kernel driver, so they are never carried.
is_base() {
  case "$1" in
    linux-vdso.so.*|ld-linux-x86-64.so.*|libc.so.*|libm.so.*|libpthread.so.*|libdl.so.*|\
    librt.so.*|libresolv.so.*|libutil.so.*|libanl.so.*|libnsl.so.*|libmvec.so.*|\
    libstdc++.so.*|libgcc_s.so.*) return 0 ;;
  esac
  return 1
}
is_gl_vendor() {
  case "$1" in
    libGLX_*|libEGL_*|libGLESv1_CM_*|libGLESv2_*|libnvidia-*|libcuda.so.*|libgallium*|\
    libglapi.so.*|libgbm.so.*|libdrm*.so.*|libLLVM*) return 0 ;;
  esac
  return 1
}
# glvnd's dispatchers: vendor-neutral, kept apart (lib/glvnd) so that run.sh
# uses the target's own copies when it has them.
is_glvnd() {
  case "$1" in
    libGL.so.1|libGLX.so.0|libGLdispatch.so.0|libOpenGL.so.0|libEGL.so.1|libGLESv2.so.2) return 0 ;;
  esac
  return 1
}

declare -A SEEN=()
MANIFEST="$B/MANIFEST.txt"
: > "$MANIFEST.tmp"
# Copy the non-base libraries an ELF file needs (ldd resolves the whole tree).
carry_deps() {
  local elf=$1 line soname path dest
  while read -r line; do
    soname=${line%% *}
    path=$(sed -n 's/.*=> \(\/[^ ]*\) .*/\1/p' <<<"$line")
    [ -n "$path" ] || continue
    [ -z "${SEEN[$soname]:-}" ] || continue
    SEEN[$soname]=1
    if is_base "$soname" || is_gl_vendor "$soname"; then
      echo "excluded $soname ($path)" >> "$MANIFEST.tmp"
      continue
    fi
    if is_glvnd "$soname"; then dest="$B/lib/glvnd"; else dest="$B/lib"; fi
    cp -L "$path" "$dest/$soname"
    local real pkg
    real=$(readlink -f "$path")
    pkg=$(dpkg -S "$real" 2>/dev/null | sed -n 1p | cut -d: -f1 || true)
    [ -n "$pkg" ] || pkg=$(dpkg -S "$path" 2>/dev/null | sed -n 1p | cut -d: -f1 || true)
    if [ -n "$pkg" ]; then
      echo "carried ${dest#$B/}/$soname from $pkg $(dpkg-query -W -f='${Version}' "$pkg")" >> "$MANIFEST.tmp"
      if [ -f "/usr/share/doc/$pkg/copyright" ]; then
        cp "/usr/share/doc/$pkg/copyright" "$B/licenses/$pkg.copyright"
      fi
    else
      echo "carried ${dest#$B/}/$soname (built here: $real)" >> "$MANIFEST.tmp"
    fi
  done < <(ldd "$elf" | sed 's/^[[:space:]]*//')
}

cp "$BENCH" "$B/bin/"
cp "$XVFB" "$B/bin/Xvfb"
carry_deps "$B/bin/TetVolumeGPUBench"
carry_deps "$B/bin/Xvfb"
# The headless EGL window (when the module has it) opens libEGL.so.1 with
# dlopen, so ldd does not see it: the dispatcher travels anyway.
# (Pipes are read whole: a reader that stops early fails them under pipefail.)
LDCACHE=$(ldconfig -p)
for extra in libEGL.so.1 libOpenGL.so.0; do
  p=$(awk -v n="$extra" '$1 == n && /x86-64/ {print $NF}' <<<"$LDCACHE" | sed -n 1p)
  if [ -n "$p" ] && [ -z "${SEEN[$extra]:-}" ]; then
    SEEN[$extra]=1
    cp -L "$p" "$B/lib/glvnd/$extra"
    echo "carried lib/glvnd/$extra from $(dpkg -S "$(readlink -f "$p")" | sed -n 1p | cut -d: -f1)" >> "$MANIFEST.tmp"
  fi
done
cp "$SRC/LICENSE"* "$B/licenses/" 2>/dev/null || true

# Nothing of VTK may resolve outside the bundle.
for f in "$B/bin/TetVolumeGPUBench" "$B"/lib/*.so*; do
  deps=$(LD_LIBRARY_PATH="$B/lib:$B/lib/glvnd" ldd "$f")
  if grep -E 'libvtk.* => /' <<<"$deps" | grep -v "=> $B/"; then
    die "$f: a VTK library resolves outside the bundle"
  fi
  if grep -q 'not found' <<<"$deps"; then
    die "$f: a library is not found inside the bundle"
  fi
done
strip --strip-unneeded "$B/bin/TetVolumeGPUBench" "$B"/lib/libvtkRenderingTetVolume* 2>/dev/null || true

# Xvfb's keyboard maps (passed by -xkbdir; xkbcomp itself has a fixed path).
cp -r /usr/share/X11/xkb "$B/share/xkb"
cp "$SRC/Data/lox-post/postxyz.bin" "$SRC/Data/lox-post/postq.bin" "$B/data/lox-post/"
cp "$SRC/Data/PROVENANCE.md" "$B/data/"
cp "$SRC/Benchmarks/run.sh" "$B/run.sh"
cp "$SRC/Benchmarks/bundle-README.md" "$B/README.md"
chmod +x "$B/run.sh"

# What the target must have: the newest glibc and libstdc++ symbol versions used.
need() {
  objdump -T "$B/bin/"* "$B"/lib/*.so* "$B"/lib/glvnd/*.so* 2>/dev/null |
    grep -o "$1_[0-9.]*" | sort -V -u | tail -1
}
{
  echo "TetVolume GPU bundle, built $(date -u +%Y-%m-%dT%H:%MZ) on $(. /etc/os-release; echo "$PRETTY_NAME")"
  echo "commit $(git -C "$SRC" rev-parse --short HEAD 2>/dev/null || echo unknown)$(git -C "$SRC" diff --quiet 2>/dev/null || echo ' (with local changes)')"
  echo "needs on the target: $(need GLIBC), $(need GLIBCXX), $(need CXXABI)"
  echo
  sort "$MANIFEST.tmp"
} > "$MANIFEST"
rm "$MANIFEST.tmp"
sed -n '3p' "$MANIFEST" | sed 's/^needs on the target: //' > "$B/lib/REQUIRES"

tar -C "$OUTDIR" -czf "$OUTDIR/$NAME.tar.gz" "$NAME"
bytes=$(stat -c %s "$OUTDIR/$NAME.tar.gz")
mib=$(awk -v b="$bytes" 'BEGIN {printf "%.1f", b / 1048576}')
echo "gpu-bundle: $B ($(du -sh "$B" | cut -f1)), $OUTDIR/$NAME.tar.gz ($mib MiB)"
[ "$bytes" -le $((LIMIT_MIB * 1048576)) ] || die "archive is $mib MiB, over the $LIMIT_MIB MiB limit"
