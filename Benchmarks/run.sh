#!/usr/bin/env bash
# Runs TetVolumeGPUBench from this bundle (see README.md next to it).
#
#   ./run.sh [--window auto|x|xvfb|headless] [--out DIR] [benchmark options]
#
# benchmark options: --sizes 1024,2048 --frames 20 --warmup 3
#   --mappers raycast,cellproj,vtk-pt --cameras oblique,parallel,closeup
#
# --window auto (default): an existing DISPLAY, else the carried Xvfb.
#   x: the X server of $DISPLAY.  xvfb: always the carried Xvfb.
#   headless: no X at all (DISPLAY unset, TETVOLUME_HEADLESS=egl), for a
#   module that has its headless EGL window (vtkTetHeadlessRenderWindow).
set -uo pipefail

HERE=$(cd "$(dirname "$0")" && pwd)
WINDOW=auto
OUT=""
ARGS=()
while [ $# -gt 0 ]; do
  case "$1" in
    --window) WINDOW=${2:?--window needs a value}; shift 2 ;;
    --out) OUT=${2:?--out needs a value}; shift 2 ;;
    -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) ARGS+=("$1"); shift ;;
  esac
done
case "$WINDOW" in auto|x|xvfb|headless) ;; *) echo "run.sh: --window is auto, x, xvfb or headless" >&2; exit 2 ;; esac
[ -n "$OUT" ] || OUT="$PWD/results-$(hostname -s)-$(date -u +%Y%m%dT%H%M%SZ)"
mkdir -p "$OUT"

say() { echo "run.sh: $*" >&2; }

# The bundle's libraries were built against Debian 12's glibc and libstdc++.
if [ -f "$HERE/lib/REQUIRES" ]; then
  need=$(grep -o 'GLIBC_[0-9.]*' "$HERE/lib/REQUIRES" | sed 's/GLIBC_//')
  have=$(getconf GNU_LIBC_VERSION 2>/dev/null | awk '{print $2}')
  if [ -n "$need" ] && [ -n "$have" ] &&
     [ "$(printf '%s\n%s\n' "$need" "$have" | sort -V | sed -n 1p)" != "$need" ]; then
    say "this machine has glibc $have; the bundle needs $(cat "$HERE/lib/REQUIRES")"
    say "(Debian 12, Ubuntu 23.04 or newer, RHEL 10).  Rebuild the bundle on an older"
    say "distribution, or run it in a debian:12 container with the GPU passed through."
    exit 1
  fi
fi

# glvnd's dispatchers: the machine's own if it has them (they match its
# vendor libraries), else the carried ones.
# (The cache is read once: grep -q closing a pipe early fails it under pipefail.)
LDCACHE=$(ldconfig -p 2>/dev/null || true)
has_lib() { grep -q "$1 .*x86-64" <<<"$LDCACHE"; }
LIBS="$HERE/lib"
if ! has_lib libGLX.so.0; then
  LIBS="$LIBS:$HERE/lib/glvnd"
  say "no libglvnd on this machine: using the bundle's dispatchers (lib/glvnd)"
fi
has_nvidia() { [ -e /proc/driver/nvidia/version ] || command -v nvidia-smi >/dev/null 2>&1; }

XVFB_PID=""
cleanup() { [ -n "$XVFB_PID" ] && kill "$XVFB_PID" 2>/dev/null; }
trap cleanup EXIT

start_xvfb() {
  local missing=()
  # Both are opened by Xvfb from paths compiled into it, so they cannot
  # come from the bundle.
  [ -x /usr/bin/xkbcomp ] || missing+=("/usr/bin/xkbcomp (Debian/Ubuntu: apt-get install x11-xkb-utils; RHEL: dnf install xorg-x11-xkb-utils)")
  if [ ! -e /usr/lib/x86_64-linux-gnu/dri/swrast_dri.so ]; then
    missing+=("/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so, Mesa's GLX server side for Xvfb (Debian/Ubuntu: apt-get install libgl1-mesa-dri; elsewhere link that path to the distribution's swrast_dri.so, e.g. /usr/lib64/dri/swrast_dri.so)")
  fi
  if [ ${#missing[@]} -gt 0 ]; then
    say "the carried Xvfb cannot start here; install:"
    for m in "${missing[@]}"; do say "  $m"; done
    say "or use an X server of your own (DISPLAY=... ./run.sh --window x)."
    exit 1
  fi
  local n
  for n in $(seq 90 199); do
    [ -e "/tmp/.X$n-lock" ] || [ -e "/tmp/.X11-unix/X$n" ] || break
  done
  LD_LIBRARY_PATH="$LIBS" "$HERE/bin/Xvfb" ":$n" -screen 0 1280x1024x24 -noreset \
    -nolisten tcp -xkbdir "$HERE/share/xkb" > "$OUT/xvfb.log" 2>&1 &
  XVFB_PID=$!
  # A loaded machine can take seconds to bring Xvfb up.
  for _ in $(seq 1 300); do
    [ -e "/tmp/.X11-unix/X$n" ] && break
    kill -0 "$XVFB_PID" 2>/dev/null || { say "Xvfb exited; its log:"; cat "$OUT/xvfb.log" >&2; exit 1; }
    sleep 0.1
  done
  [ -e "/tmp/.X11-unix/X$n" ] || { say "Xvfb :$n did not come up in 30 s; its log:"; cat "$OUT/xvfb.log" >&2; exit 1; }
  export DISPLAY=":$n"
  say "Xvfb on $DISPLAY (log: $OUT/xvfb.log)"
}

case "$WINDOW" in
  auto) if [ -n "${DISPLAY:-}" ]; then WINDOW=x; else WINDOW=xvfb; fi ;;
esac
case "$WINDOW" in
  x) [ -n "${DISPLAY:-}" ] || { say "--window x needs DISPLAY"; exit 2; } ;;
  xvfb) start_xvfb ;;
  headless) unset DISPLAY; export TETVOLUME_HEADLESS=${TETVOLUME_HEADLESS:-egl} ;;
esac
if [ "$WINDOW" != headless ] && has_lib libGLX_nvidia.so.0; then
  # GLX through the NVIDIA driver's vendor library, whatever the server says.
  export __GLX_VENDOR_LIBRARY_NAME=${__GLX_VENDOR_LIBRARY_NAME:-nvidia}
  say "__GLX_VENDOR_LIBRARY_NAME=$__GLX_VENDOR_LIBRARY_NAME"
fi

cp "$HERE/MANIFEST.txt" "$OUT/bundle-manifest.txt" 2>/dev/null
{ nvidia-smi 2>&1 || echo "no nvidia-smi"; } > "$OUT/nvidia-smi.txt"
say "results in $OUT"
LD_LIBRARY_PATH="$LIBS" "$HERE/bin/TetVolumeGPUBench" --data "$HERE/data" --out "$OUT" \
  --window "$WINDOW" "${ARGS[@]}" 2>&1 | tee "$OUT/console.log"
rc=${PIPESTATUS[0]}

renderer=$(sed -n 's/.*"gl_renderer": "\(.*\)",/\1/p' "$OUT/bench.json" 2>/dev/null)
wclass=$(sed -n 's/.*"window_class": "\(.*\)",/\1/p' "$OUT/bench.json" 2>/dev/null)
if [ "$WINDOW" = headless ] && { [ "$wclass" = vtkXOpenGLRenderWindow ] || [ -z "$wclass" ]; }; then
  say "--window headless: the window was '${wclass:-none}'; a module without its headless"
  say "window (vtkTetHeadlessRenderWindow) cannot render without X: use --window xvfb or x."
fi
if has_nvidia && ! grep -qi nvidia <<<"$renderer"; then
  say "WARNING: this machine has an NVIDIA GPU but GL ran on '${renderer:-no context}'."
  say "NVIDIA's GLX needs an X server with the NVIDIA GLX module (NV-GLX); Xvfb has none."
  say "Either: run an Xorg on the GPU (apt-get install xserver-xorg-core; nvidia-xconfig"
  say "  --allow-empty-initial-configuration --virtual=2048x2048 -o xorg.conf;"
  say "  Xorg :1 -config xorg.conf &) and DISPLAY=:1 ./run.sh --window x,"
  say "or: ./run.sh --window headless with a module that has vtkTetHeadlessRenderWindow (EGL)."
  [ $rc -eq 0 ] && rc=3
fi
exit $rc
