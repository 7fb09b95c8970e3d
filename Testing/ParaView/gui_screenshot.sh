#!/bin/sh
# The GUI check: the paraview application under Xvfb with the plugin loaded
# (PV_PLUGIN_PATH), LOX post shown by gui_scene.py with the "Viridis
# (matplotlib)" preset, and a screenshot of the screen (xwd, from x11-apps)
# once the script has finished, cropped to the window.  Fails if ParaView
# logged an error (e.g. a colour map the mappers refuse).
# gui_screenshot.sh BUILD_PARAVIEW MESH.vtu OUT.png
set -eu
build="$(cd "$1" && pwd)"; mesh="$(readlink -f "$2")"; out="$3"
here="$(cd "$(dirname "$0")" && pwd)"
tmp="$(mktemp -d)"
export PV_PLUGIN_PATH="$build/build/lib/paraview-5.11/plugins/TetVolume"
export TETVOLUME_GUI_MESH="$mesh" TETVOLUME_GUI_DONE="$tmp/done"
# A fresh settings folder: the window layout of earlier runs stays out.
export XDG_CONFIG_HOME="$tmp/config"
"$build/pv-run" xvfb-run -a -s '-screen 0 1400x900x24 -noreset' sh -c '
  timeout 600 paraview --script="$1" > "$3" 2>&1 &
  app=$!
  i=0
  while [ ! -f "$TETVOLUME_GUI_DONE" ] && [ $i -lt 500 ]; do sleep 2; i=$((i + 2)); done
  sleep "${TETVOLUME_GUI_WAIT:-20}"
  xwd -root -silent > "$2"
  kill "$app"' gui "$here/gui_scene.py" "$tmp/screen.xwd" "$tmp/paraview.log"
/usr/bin/python3 "$here/xwd2png.py" "$tmp/screen.xwd" "$out"
errors="$(grep -a ' ERR| ' "$tmp/paraview.log" || true)"
rm -rf "$tmp"
echo "gui_screenshot: wrote $out"
if [ -n "$errors" ]; then
  echo "gui_screenshot: ParaView logged errors:"; echo "$errors"; exit 1
fi
