"""What shading costs: frame times of both TetVolume mappers with shading
off and on, against VTK PT, every orbit position drawn by each in turn in
one window (as ``tetvolume bench --interleaved``).

    xvfb-run -a python Benchmarks/shading_cost.py --datasets lox,bluntfin --size 512

Run it with another build's Python (e.g. the previous commit's .venv) for
the "off against before" comparison: the ratios to VTK PT of two runs are
what compares, their absolute times move with the machine's load.
"""

import argparse
import statistics
import time

from tetvolume import mappers as registry
from tetvolume.bench.scenes import load_dataset, make_property, set_camera
from tetvolume.bench.window import open_window


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--data", default="Data")
    p.add_argument("--datasets", default="lox,bluntfin")
    p.add_argument("--cameras", default="oblique,parallel,closeup")
    p.add_argument("--size", type=int, default=512)
    p.add_argument("--frames", type=int, default=6)
    p.add_argument("--mappers", default="raycast,projection", help="ours, against vtk-pt")
    p.add_argument("--off-only", action="store_true", help="no shaded rows (older builds)")
    args = p.parse_args()
    from vtkmodules.vtkRenderingCore import vtkVolume, vtkVolumeProperty

    win, ren = open_window(args.size)
    ours = args.mappers.split(",")
    rows = [("vtk-pt", False)] + [(m, False) for m in ours]
    if not args.off_only:
        rows += [(m, True) for m in ours]
    for name in args.datasets.split(","):
        data = load_dataset(args.data, name)
        plain = make_property(data, name)
        shaded = vtkVolumeProperty()
        shaded.DeepCopy(plain)
        shaded.ShadeOn()
        for camera in args.cameras.split(","):
            entries = []
            for mapper_name, shade in rows:
                mapper, _ = registry.new_mapper(mapper_name)
                if registry.MAPPERS[mapper_name].ours:
                    mapper.CollectStatisticsOff()
                mapper.SetInputData(data)
                vol = vtkVolume()
                vol.SetMapper(mapper)
                vol.SetProperty(shaded if shade else plain)
                vol.VisibilityOff()
                ren.AddVolume(vol)
                entries.append((mapper_name + (" shaded" if shade else ""), vol, []))
            cam = ren.GetActiveCamera()
            for f in range(args.frames + 1):  # frame 0: preparation, not counted
                for _, vol, times in entries:
                    set_camera(cam, data, camera)
                    cam.Azimuth(360.0 / args.frames * f)
                    vol.VisibilityOn()
                    t0 = time.perf_counter()
                    win.Render()
                    win.WaitForCompletion()
                    if f:
                        times.append(1000.0 * (time.perf_counter() - t0))
                    vol.VisibilityOff()
            base = statistics.median(entries[0][2])
            for label, vol, times in entries:
                ms = statistics.median(times)
                print(f"{name:9s} {camera:9s} {label:18s} {ms:8.1f} ms  {base / ms:5.2f}x VTK PT",
                      flush=True)
                ren.RemoveVolume(vol)
                vol.GetMapper().ReleaseGraphicsResources(win)


if __name__ == "__main__":
    main()
