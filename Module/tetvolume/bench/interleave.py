"""``tetvolume bench --interleaved``: frame times of several mappers taken in
turn, frame by frame, in one process and one window.

The full benchmark runs each mapper's frames one after another in its own
child process, minutes apart; on a shared machine the load changes in
between, and a ratio of two medians taken minutes apart can be off by a
factor of two.  Here every orbit position is drawn by each mapper in turn
(visibility toggled, so nothing is released or uploaded again), so all
mappers see the same load and the ratios hold even when the absolute times
drift.  No accuracy, sort or memory figures: the full benchmark has those.
"""

import datetime
import json
import os
import resource
import time
from collections import OrderedDict

from .. import mappers as registry
from . import window
from .measure import machine_info, parse_capabilities, summarize
from .runner import Runner, probe_display
from .scenes import load_dataset, make_property, set_camera


def _cpu_seconds():
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


def run_scene(data, prop, win, ren, mappers, camera, frames, log):
    """One dataset, size and camera: {mapper: {first_ms, frame_ms, cpu_ms}}."""
    from vtkmodules.vtkRenderingCore import vtkVolume
    cam = ren.GetActiveCamera()
    entries = OrderedDict()
    try:
        for name in mappers:
            mapper, _ = registry.new_mapper(name)
            if registry.MAPPERS[name].ours:
                mapper.CollectStatisticsOff()
            mapper.SetInputData(data)
            vol = vtkVolume()
            vol.SetMapper(mapper)
            vol.SetProperty(prop)
            vol.VisibilityOff()
            ren.AddVolume(vol)
            entries[name] = dict(volume=vol, mapper=mapper, frame_ms=[], cpu_ms=[])
        # First frames (preparation, uploads), one mapper at a time.
        for name, e in entries.items():
            set_camera(cam, data, camera)
            e["volume"].VisibilityOn()
            t0 = time.perf_counter()
            win.Render()
            win.WaitForCompletion()
            e["first_ms"] = 1000.0 * (time.perf_counter() - t0)
            e["volume"].VisibilityOff()
        step = 360.0 / frames
        for f in range(frames):
            for name, e in entries.items():
                set_camera(cam, data, camera)
                cam.Azimuth(step * (f + 1))
                e["volume"].VisibilityOn()
                c0 = _cpu_seconds()
                t0 = time.perf_counter()
                win.Render()
                win.WaitForCompletion()
                e["frame_ms"].append(1000.0 * (time.perf_counter() - t0))
                e["cpu_ms"].append(1000.0 * (_cpu_seconds() - c0))
                e["volume"].VisibilityOff()
            log("      orbit frame %d/%d" % (f + 1, frames))
    finally:
        for e in entries.values():
            ren.RemoveVolume(e["volume"])
            e["mapper"].ReleaseGraphicsResources(win)
    return OrderedDict(
        (name, dict(first_ms=e.get("first_ms"), frame_ms=e["frame_ms"],
                    median_ms=summarize(e["frame_ms"])["median"],
                    cpu_median_ms=summarize(e["cpu_ms"])["median"]))
        for name, e in entries.items())


def report(results):
    """Markdown of the results of main()."""
    lines = ["# TetVolume interleaved frame times", "",
             "Generated %s by `%s`." % (results["generated"], " ".join(results["command"])),
             "", "- Machine: %s" % results["machine_line"],
             "- OpenGL: %s" % results["gl_line"],
             "- %d orbit frames per scene; each orbit position is drawn by every mapper in "
             "turn, in one process and one window (see tetvolume/bench/interleave.py), so the "
             "ratios compare the mappers under the same load." % results["frames"], "",
             "frame ms: median wall-clock frame time (Render() + WaitForCompletion()); "
             "x VTK PT: speed relative to vtkProjectedTetrahedraMapper with its default sort "
             "in the same frames (>1 = faster); CPU ms: median CPU time of the process per "
             "frame (all threads).", ""]
    for scene in results["scenes"]:
        lines.append("## %s, %dx%d, %s camera" % (scene["dataset"], scene["size"],
                                                  scene["size"], scene["camera"]))
        lines.append("")
        lines.append("| mapper | frame ms | x VTK PT | CPU ms | first frame ms |")
        lines.append("|---|---:|---:|---:|---:|")
        base = scene["mappers"].get("vtk-pt", {}).get("median_ms")
        for name, m in scene["mappers"].items():
            ratio = "%.2f" % (base / m["median_ms"]) if base and m["median_ms"] else "n/a"
            lines.append("| %s | %.1f | %s | %.0f | %.0f |" % (
                name, m["median_ms"], ratio, m["cpu_median_ms"], m["first_ms"]))
        lines.append("")
    return "\n".join(lines) + "\n"


def main(args, cfg, argv):
    """Run the interleaved scenes of cfg; writes OUT/INTERLEAVED.md and
    OUT/interleaved.json."""
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)

    def log(msg):
        if not args.quiet:
            print(msg, flush=True)

    # A window opened here without a display would abort the process: try one
    # in a child first, which says how to get a display when there is none.
    probe_display(Runner(out, cfg["timeout"], verbose=False), argv)
    window.import_rendering()
    mappers = [m for m in cfg["mappers"] if not registry.MAPPERS[m].cpu]
    if len(mappers) < len(cfg["mappers"]):
        log("  (the CPU mappers are left out: seconds per frame each)")
    win, ren = window.open_window(min(cfg["sizes"]))
    win.Render()
    win.WaitForCompletion()
    gl = parse_capabilities(win.ReportCapabilities())
    info = machine_info()
    results = OrderedDict(
        generated=datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
        command=["tetvolume", "bench"] + list(argv),
        machine_line="%s, %s cores, load average at start %s" % (
            info.get("cpu_model"), info.get("cores"),
            ", ".join("%.2f" % x for x in info.get("load_average_at_start") or [])),
        gl_line="%s | %s | %s" % (gl.get("vendor"), gl.get("renderer"), gl.get("version")),
        frames=cfg["frames"], scenes=[])
    for name in cfg["datasets"]:
        data = load_dataset(os.path.abspath(args.data), name)
        prop = make_property(data, name)
        for size in cfg["sizes"]:
            win.SetSize(size, size)
            for camera in cfg["cameras"]:
                log("  %s %d %s: %s" % (name, size, camera, ", ".join(mappers)))
                scene = run_scene(data, prop, win, ren, mappers, camera, cfg["frames"], log)
                results["scenes"].append(
                    OrderedDict(dataset=name, size=size, camera=camera, mappers=scene))
    with open(os.path.join(out, "interleaved.json"), "w") as f:
        json.dump(results, f, indent=1)
    text = report(results)
    with open(os.path.join(out, "INTERLEAVED.md"), "w") as f:
        f.write(text)
    log(text)
    return 0
