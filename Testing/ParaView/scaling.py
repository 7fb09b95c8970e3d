"""Frame time of the TetVolume plugin in pvbatch at any rank count (for
docs/SCALING.md; a measurement, not a test).

mpiexec -n N /usr/bin/time -f 'rank max RSS %M KB' pvbatch scaling.py
    --plugin TetVolume.so --mesh lox.vtu --scalars VelocityMagnitude
    [--mapper raycast] [--size 512] [--frames 6]

Prints the first frame (redistribution, mesh preparation and upload, shader
builds) and each further frame (camera turned 3 degrees: rendering and IceT
compositing only) and rank 0's piece.  With
PARAVIEW_LOG_RENDERING_VERBOSITY=INFO every rank also logs IceT's times per
frame (run_scaling.sh sums them up).
"""
import argparse
import os
import statistics
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tvscene  # noqa: E402
import pv_scene  # noqa: E402
from paraview.simple import GetActiveCamera, LoadPlugin, Render  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--plugin", required=True)
    ap.add_argument("--mesh", required=True)
    ap.add_argument("--scalars", required=True)
    ap.add_argument("--mapper", default="raycast", choices=sorted(tvscene.MAPPERS))
    ap.add_argument("--size", type=int, default=512)
    ap.add_argument("--frames", type=int, default=6)
    args = ap.parse_args()
    LoadPlugin(args.plugin, remote=False, ns=globals())
    reader, bounds, tf = pv_scene.load(args.mesh, args.scalars)
    view = pv_scene.view(args.size)
    disp = pv_scene.show(reader, view, args.scalars, tf, args.mapper)
    pv_scene.set_camera(view, tvscene.camera(bounds, "oblique"))
    t0 = time.perf_counter()
    Render(view)
    first = time.perf_counter() - t0
    times = []
    for i in range(args.frames):
        GetActiveCamera().Azimuth(3.0)
        t0 = time.perf_counter()
        Render(view)
        times.append(time.perf_counter() - t0)
    mapper = disp.GetClientSideObject().GetActiveRepresentation().GetActiveVolumeMapper()
    piece = mapper.GetInputDataObject(0, 0)
    print("scaling: mapper %s size %d first frame %.2f s, frames %s s, median %.3f s, "
          "rank 0 piece %d cells"
          % (args.mapper, args.size, first, " ".join("%.3f" % t for t in times),
             statistics.median(times), piece.GetNumberOfCells() if piece else 0))


if __name__ == "__main__":
    main()
