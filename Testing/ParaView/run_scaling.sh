#!/bin/sh
# The measurements of docs/SCALING.md: scaling.py at 1, 2 and 4 ranks, each
# rank's peak memory (/usr/bin/time), ParaView's redistribution time (its
# data-movement log).  run_scaling.sh BUILD_PARAVIEW MESH.vtu SCALARS [MAPPER] [SIZE]
set -u
build="$(cd "$1" && pwd)"; mesh="$(readlink -f "$2")"; scalars="$3"
mapper="${4:-raycast}"; size="${5:-512}"
here="$(cd "$(dirname "$0")" && pwd)"
plugin="$build/build/lib/paraview-5.11/plugins/TetVolume/TetVolume.so"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export PARAVIEW_LOG_DATA_MOVEMENT_VERBOSITY=INFO
for n in 1 2 4; do
  echo "== $n rank(s), $mapper, ${size}x$size"
  "$build/pv-run" xvfb-run -a -s '-screen 0 1280x1024x24 -noreset' timeout 900 \
    mpiexec --allow-run-as-root --oversubscribe -n "$n" \
    /usr/bin/time -f 'scaling: rank max RSS %M KB' \
    pvbatch "$here/scaling.py" --plugin "$plugin" --mesh "$mesh" --scalars "$scalars" \
      --mapper "$mapper" --size "$size" 2>&1 | sed 's/\x1b\[[0-9;]*m//g' |
    grep -E "^scaling:|s: Using ordered compositing w/ data redistribution|regenerate kd-tree" |
    grep -v " 0.0[0-9][0-9] s: Using"
done
