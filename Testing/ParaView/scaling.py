"""Frame time of the TetVolume plugin in pvbatch at any rank count (for
docs/SCALING.md; a measurement, not a test).

mpiexec -n N /usr/bin/time -f 'rank max RSS %M KB' pvbatch scaling.py
    --plugin TetVolume.so --mesh lox.vtu --scalars VelocityMagnitude
    [--mapper raycast] [--size 512] [--frames 6]

Prints the first frame (redistribution, mesh preparation and upload, shader
builds) and each further frame (camera turned 3 degrees: rendering and IceT
compositing only), and rank 0's piece.
"""
import argparse
import os
import statistics
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tvscene  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--plugin", required=True)
    ap.add_argument("--mesh", required=True)
    ap.add_argument("--scalars", required=True)
    ap.add_argument("--mapper", default="raycast")
    ap.add_argument("--size", type=int, default=512)
    ap.add_argument("--frames", type=int, default=6)
    args = ap.parse_args()
    LoadPlugin(args.plugin, remote=False, ns=globals())
    reader = XMLUnstructuredGridReader(FileName=[args.mesh])
    reader.UpdatePipeline()
    bounds = reader.GetDataInformation().GetBounds()
    length = sum((bounds[2 * i + 1] - bounds[2 * i]) ** 2 for i in range(3)) ** 0.5
    tf = tvscene.transfer_function(reader.PointData[args.scalars].GetRange(), length)
    view = CreateView("RenderView")
    view.ViewSize = [args.size, args.size]
    view.OrientationAxesVisibility = 0
    view.UseFXAA = 0
    disp = Show(reader, view)
    disp.SetRepresentationType("TetVolume")
    ColorBy(disp, ("POINTS", args.scalars))
    lut = GetColorTransferFunction(args.scalars)
    lut.AutomaticRescaleRangeMode = "Never"
    lut.RGBPoints = [v for node in tf["color"] for v in node]
    GetOpacityTransferFunction(args.scalars).Points = [
        v for x, a in tf["opacity"] for v in (x, a, 0.5, 0.0)]
    disp.ScalarOpacityUnitDistance = tf["unit_distance"]
    disp.TetVolumeMapper = tvscene.MAPPERS[args.mapper]
    cam = tvscene.camera(bounds, "oblique")
    view.CameraPosition = cam["position"]
    view.CameraFocalPoint = cam["focal_point"]
    view.CameraViewUp = cam["view_up"]
    view.CameraViewAngle = cam["view_angle"]
    t0 = time.perf_counter()
    Render(view)
    first = time.perf_counter() - t0
    times = []
    for _ in range(args.frames):
        GetActiveCamera().Azimuth(3.0)
        t0 = time.perf_counter()
        Render(view)
        times.append(time.perf_counter() - t0)
    rep = disp.GetClientSideObject().GetActiveRepresentation()
    piece = rep.GetActiveVolumeMapper().GetInputDataObject(0, 0)
    print("scaling: mapper %s size %d first frame %.2f s, frames %s s, median %.3f s, "
          "rank 0 piece %d cells" % (args.mapper, args.size, first,
                                      " ".join("%.3f" % t for t in times),
                                      statistics.median(times),
                                      piece.GetNumberOfCells() if piece else 0))


if __name__ == "__main__":
    main()
