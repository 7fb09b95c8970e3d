"""Frame times with and without clipping planes, interleaved in one window.

    xvfb-run -a -s '-screen 0 1280x1024x24 -noreset' .venv/bin/python scripts/bench-clip.py \
        --data Data --dataset lox --size 512 --frames 6

Every orbit position is drawn in turn by each mapper without planes, with
one plane that keeps the whole mesh (the clipping variant's own cost) and
with one through the mesh's centre (half the mesh cut away), so the ratios
compare them under the same load (as ``tetvolume bench --interleaved``,
whose scenes, transfer functions and cameras it uses).  Prints a Markdown
table of median frame times.
"""

import argparse
import statistics
import time

import tetvolume  # noqa: F401  (registers the OpenGL back ends)
from tetvolume.bench.scenes import load_dataset, make_property, set_camera
from tetvolume.bench.window import open_window
from vtkmodules.vtkCommonDataModel import vtkPlane
from vtkmodules.vtkRenderingCore import vtkVolume


def plane(origin, normal):
    p = vtkPlane()
    p.SetOrigin(*origin)
    p.SetNormal(*normal)
    return p


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--data", default="Data")
    ap.add_argument("--dataset", default="lox")
    ap.add_argument("--size", type=int, default=512)
    ap.add_argument("--frames", type=int, default=6)
    ap.add_argument("--cameras", default="oblique,parallel,closeup")
    ap.add_argument("--mappers", default="raycast,projection")
    args = ap.parse_args()
    data = load_dataset(args.data, args.dataset)
    prop = make_property(data, args.dataset)
    b = data.GetBounds()
    c = [0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])]
    normal = (0.3, -0.8, 0.5)
    far = [c[i] - 2.0 * data.GetLength() * normal[i] for i in range(3)]
    variants = {"off": None, "plane keeping all": plane(far, normal),
                "plane through the centre": plane(c, normal)}
    classes = {"raycast": tetvolume.vtkGPUTetraRayCastMapper,
               "projection": tetvolume.vtkGPUCellProjectionMapper}
    win, ren = open_window(args.size)
    cam = ren.GetActiveCamera()
    print("| %s %d², median ms | %s |" % (args.dataset, args.size, " | ".join(
        args.cameras.split(","))))
    print("|---|" + "---:|" * len(args.cameras.split(",")))
    rows = {}
    for camera in args.cameras.split(","):
        entries = []
        for m in args.mappers.split(","):
            for label, p in variants.items():
                mapper = classes[m]()
                mapper.CollectStatisticsOff()
                mapper.SetInputData(data)
                if p is not None:
                    mapper.AddClippingPlane(p)
                vol = vtkVolume()
                vol.SetMapper(mapper)
                vol.SetProperty(prop)
                vol.VisibilityOff()
                ren.AddVolume(vol)
                entries.append(("%s, %s" % (m, label), vol, mapper, []))
        for _, vol, _, _ in entries:  # first frames: preparation, shaders
            set_camera(cam, data, camera)
            vol.VisibilityOn()
            win.Render()
            win.WaitForCompletion()
            vol.VisibilityOff()
        for f in range(args.frames):
            for _, vol, _, times in entries:
                set_camera(cam, data, camera)
                cam.Azimuth(360.0 / args.frames * (f + 1))
                vol.VisibilityOn()
                t0 = time.perf_counter()
                win.Render()
                win.WaitForCompletion()
                times.append(1000.0 * (time.perf_counter() - t0))
                vol.VisibilityOff()
        for name, vol, mapper, times in entries:
            rows.setdefault(name, []).append(statistics.median(times))
            ren.RemoveVolume(vol)
            mapper.ReleaseGraphicsResources(win)
    for name, values in rows.items():
        print("| %s | %s |" % (name, " | ".join("%.0f" % v for v in values)))


if __name__ == "__main__":
    main()
