#!/bin/sh
# The measurements of docs/SCALING.md: scaling.py at 1, 2 and 4 ranks, each
# rank's peak memory (/usr/bin/time), ParaView's redistribution time (its
# data-movement log) and IceT's per-rank times of each later frame (its
# rendering log; scaling_summary.py sums them up).
# run_scaling.sh BUILD_PARAVIEW MESH.vtu SCALARS [MAPPER] [SIZE] [RANKS...]
set -u
build="$(cd "$1" && pwd)"; mesh="$(readlink -f "$2")"; scalars="$3"
mapper="${4:-raycast}"; size="${5:-512}"
if [ $# -ge 5 ]; then shift 5; else shift $#; fi
ranks="${*:-1 2 4}"
here="$(cd "$(dirname "$0")" && pwd)"
plugin="$build/build/lib/paraview-5.11/plugins/TetVolume/TetVolume.so"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export PARAVIEW_LOG_DATA_MOVEMENT_VERBOSITY=INFO PARAVIEW_LOG_RENDERING_VERBOSITY=INFO
for n in $ranks; do
  echo "== $n rank(s), $mapper, ${size}x$size"
  "$build/pv-run" xvfb-run -a -s '-screen 0 1280x1024x24 -noreset' timeout 900 \
    mpiexec --allow-run-as-root --oversubscribe -n "$n" \
    /usr/bin/time -f 'scaling: rank max RSS %M KB' \
    pvbatch "$here/scaling.py" --plugin "$plugin" --mesh "$mesh" --scalars "$scalars" \
      --mapper "$mapper" --size "$size" 2>&1 | sed 's/\x1b\[[0-9;]*m//g' |
    python3 "$here/scaling_summary.py"
done
