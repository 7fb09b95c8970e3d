"""Interactive frames: ``python -m tetvolume.bench.interactive``.

Each of our mappers draws an orbit of one scene with the render window's
desired update rate raised (``--rate``, 5 frames per second by default), as
VTK's interactor does while the user drags, so that AutoAdjustSampleDistances
lowers the image sampling; then the still render (the window's default rate
of 0.0001).  Reported per mapper: the median wall clock of an interactive
frame (``Render()`` + ``WaitForCompletion()``), the image sample distance the
frames settled at, the PSNR of one more interactive frame (its distance
given) against the still (full-resolution) frame of the same camera (:func:`tetvolume.images.compare`)
and VTK PT's median full frame of the same scene in the same run.

Usage::

    xvfb-run -a python -m tetvolume.bench.interactive --data Data --size 1024 --rate 5
"""

import argparse
import json
import statistics
import sys
import time

from .measure import machine_info, parse_capabilities
from .scenes import load_dataset, make_property, set_camera
from .window import import_rendering, open_window, read_rgb


def _orbit(win, ren, frames, step):
    times = []
    for _ in range(frames):
        ren.GetActiveCamera().Azimuth(step)
        start = time.perf_counter()
        win.Render()
        win.WaitForCompletion()
        times.append(1000.0 * (time.perf_counter() - start))
    return times


def run_mapper(name, data, prop, size, camera, rate, frames, step):
    """One mapper's row: interactive frames at `rate`, then the still frame."""
    tetvolume = import_rendering()
    from vtkmodules.vtkRenderingCore import vtkVolume
    from ..images import compare
    mapper, _ = tetvolume.mappers.new_mapper(name)
    if hasattr(mapper, "SetCollectStatistics"):
        mapper.SetCollectStatistics(False)
    mapper.SetInputData(data)
    win, ren = open_window(size)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    ren.AddVolume(volume)
    set_camera(ren.GetActiveCamera(), data, camera)
    win.Render()  # the first frame: mesh preparation and upload, untimed
    win.WaitForCompletion()
    row = dict(mapper=name, size=size, camera=camera)
    interactive = hasattr(mapper, "GetLastImageSampleDistance")
    if interactive:
        win.SetDesiredUpdateRate(rate)
        _orbit(win, ren, 3, step)  # settling: the distance follows the last frames' times
        times = _orbit(win, ren, frames, step)
        row["interactive_frame_ms"] = statistics.median(times)
        row["interactive_frame_ms_max"] = max(times)
        row["image_sample_distance"] = mapper.GetLastImageSampleDistance()
        coarse = read_rgb(win)  # one more interactive frame, same camera
        row["grab_image_sample_distance"] = mapper.GetLastImageSampleDistance()
        win.SetDesiredUpdateRate(0.0001)
    start = time.perf_counter()
    win.Render()
    win.WaitForCompletion()
    row["still_frame_ms"] = 1000.0 * (time.perf_counter() - start)
    if interactive:
        row["still_image_sample_distance"] = mapper.GetLastImageSampleDistance()
        row["psnr_vs_still"] = compare(coarse, read_rgb(win)).psnr
    else:
        row["full_frame_ms"] = statistics.median(_orbit(win, ren, frames, step))
    row["gl"] = parse_capabilities(win.ReportCapabilities())
    win.Finalize()
    return row


def main(argv=None):
    p = argparse.ArgumentParser(prog="python -m tetvolume.bench.interactive",
                                description=__doc__.split("\n\n")[0])
    p.add_argument("--data", default="Data")
    p.add_argument("--dataset", default="lox")
    p.add_argument("--size", type=int, default=1024)
    p.add_argument("--camera", default="oblique", choices=("oblique", "parallel", "closeup"))
    p.add_argument("--rate", type=float, default=5.0, help="desired update rate while interacting")
    p.add_argument("--frames", type=int, default=8, help="timed interactive frames")
    p.add_argument("--mappers", nargs="+", default=["raycast", "projection", "vtk-pt"])
    p.add_argument("--json", help="write the rows to this file")
    args = p.parse_args(argv)
    data = load_dataset(args.data, args.dataset)
    prop = make_property(data, args.dataset)
    rows = [run_mapper(m, data, prop, args.size, args.camera, args.rate, args.frames, 4.0)
            for m in args.mappers]
    pt = next((r["full_frame_ms"] for r in rows if r["mapper"] == "vtk-pt"), None)
    print(f"{args.dataset} {args.size}x{args.size} {args.camera}, desired update rate "
          f"{args.rate:g} fps ({1000.0 / args.rate:.0f} ms a frame)")
    for r in rows:
        if "interactive_frame_ms" in r:
            ratio = f", {pt / r['interactive_frame_ms']:.2f}x VTK PT's full frame" if pt else ""
            print(f"  {r['mapper']:<11} interactive {r['interactive_frame_ms']:7.1f} ms "
                  f"(max {r['interactive_frame_ms_max']:.1f}) at image sample distance "
                  f"{r['image_sample_distance']:.2f}{ratio}; PSNR vs still "
                  f"{r['psnr_vs_still']:.1f} dB (a frame at "
                  f"{r['grab_image_sample_distance']:.2f}); still {r['still_frame_ms']:.0f} ms "
                  f"(distance {r['still_image_sample_distance']:g})")
        else:
            print(f"  {r['mapper']:<11} full frame {r['full_frame_ms']:7.1f} ms")
    if rows:
        print("  GL:", rows[0]["gl"].get("renderer", "?"))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(dict(machine=machine_info(), rows=rows), f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
