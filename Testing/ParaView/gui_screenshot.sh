#!/bin/sh
# The GUI check: the paraview application under Xvfb with the plugin loaded
# (PV_PLUGIN_PATH), LOX post shown by gui_scene.py, and a screenshot of the
# whole screen (xwd) after the window has settled.
# gui_screenshot.sh BUILD_PARAVIEW MESH.vtu OUT.png   (needs x11-apps, for xwd)
set -eu
build="$(cd "$1" && pwd)"; mesh="$(readlink -f "$2")"; out="$3"
here="$(cd "$(dirname "$0")" && pwd)"
export PV_PLUGIN_PATH="$build/build/lib/paraview-5.11/plugins/TetVolume"
export TETVOLUME_GUI_MESH="$mesh"
xwdfile="$(mktemp)"
"$build/pv-run" xvfb-run -a -s '-screen 0 1400x900x24 -noreset' sh -c '
  timeout 300 paraview --script="$1" &
  app=$!
  sleep "${TETVOLUME_GUI_WAIT:-60}"
  xwd -root -silent > "$2"
  kill "$app"' gui "$here/gui_scene.py" "$xwdfile"
/usr/bin/python3 "$here/xwd2png.py" "$xwdfile" "$out"
rm -f "$xwdfile"
echo "gui_screenshot: wrote $out"
