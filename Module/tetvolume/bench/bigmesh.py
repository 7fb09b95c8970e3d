"""Big meshes and time series: ``python -m tetvolume.bench.bigmesh``.

Big meshes: an n^3 grid of cubes split into tets (vtkDataSetTriangleFilter,
5 tets a cube), each size in a child process of its own so that its peak
memory is its own.  Per size: the mesh's preparation stage by stage
(vtkTetMesh::GetStageSeconds), the first frame of a fresh ray caster (mesh
preparation, uploads and the frame), the later frames, and the process's
peak resident memory during them (VmHWM, reset after the grid was made)
against the grid's own size (GetActualMemorySize).  Then the slope of each
against the tet count on a log-log plot.

Time series: LOX post with new point scalars every frame (same mesh), frame
times of both mappers against a still frame and against VTK PT, all in one
process, each mapper in its own window, interleaved frame by frame; the mesh
must not be rebuilt (vtkTetMesh::GetNumberOfBuilds).

It needs a window: run it under Xvfb.
"""

import argparse
import json
import math
import os
import subprocess
import sys
import time


def _vm(field):
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith(field + ":"):
                return int(line.split()[1]) * 1024
    return 0


def _reset_peak():
    # Linux: writing 5 resets VmHWM to the current resident size.
    with open("/proc/self/clear_refs", "w") as f:
        f.write("5")


def make_grid(n):
    """An n^3 grid of unit cubes split into tets, with a smooth point scalar."""
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter
    image = vtkImageData()
    image.SetDimensions(n + 1, n + 1, n + 1)
    image.SetSpacing(1.0 / n, 1.0 / n, 1.0 / n)
    i = np.arange(n + 1) / n
    z, y, x = np.meshgrid(i, i, i, indexing="ij")
    r = np.sqrt((x - 0.5) ** 2 + (y - 0.5) ** 2 + (z - 0.5) ** 2)
    values = (np.cos(9.0 * r) * np.exp(-2.0 * r) + 0.3 * x).ravel().astype(np.float32)
    array = numpy_to_vtk(values, deep=1)
    array.SetName("field")
    image.GetPointData().SetScalars(array)
    split = vtkDataSetTriangleFilter()
    split.SetInputData(image)
    split.TetrahedraOnlyOn()
    split.Update()
    grid = split.GetOutput()
    grid.GetPointData().SetActiveScalars("field")
    return grid


def _property(data, name="lox"):
    from .scenes import make_property
    return make_property(data, name)


def _render_ms(win):
    t = time.perf_counter()
    win.Render()
    return 1000.0 * (time.perf_counter() - t)


def worker_bigmesh(n, size, frames):
    from vtkmodules.vtkRenderingCore import vtkVolume
    from .scenes import set_camera
    from .window import import_rendering, open_window
    tv = import_rendering()
    win, ren = open_window(size)
    win.Render()
    # Compile the ray caster's shaders on a small mesh first, so that the
    # first frame's CPU time less a still frame's is the big mesh's
    # preparation and upload.
    small = make_grid(4)
    warm = tv.vtkGPUTetraRayCastMapper()
    warm.SetInputData(small)
    warm_volume = vtkVolume()
    warm_volume.SetMapper(warm)
    warm_volume.SetProperty(_property(small))
    ren.AddVolume(warm_volume)
    set_camera(ren.GetActiveCamera(), small, "oblique")
    win.Render()
    ren.RemoveVolume(warm_volume)
    warm.ReleaseGraphicsResources(win)
    grid = make_grid(n)
    grid_bytes = grid.GetActualMemorySize() * 1024
    # The mesh's preparation alone, wall clock and CPU time of all threads
    # (the CPU time does not depend on what else loads the machine).
    alone = tv.vtkTetMesh()
    wall, cpu = time.perf_counter(), time.process_time()
    alone.Build(grid)
    build_wall, build_cpu = time.perf_counter() - wall, time.process_time() - cpu
    del alone
    rss_before = _vm("VmRSS")
    _reset_peak()
    mapper = tv.vtkGPUTetraRayCastMapper()
    mapper.SetInputData(grid)
    vol = vtkVolume()
    vol.SetMapper(mapper)
    vol.SetProperty(_property(grid))
    ren.AddVolume(vol)
    set_camera(ren.GetActiveCamera(), grid, "oblique")
    cpu = time.process_time()
    first = _render_ms(win)
    first_cpu = time.process_time() - cpu
    prepare = mapper.GetLastPrepareMilliseconds()
    cpu = time.process_time()
    still = _render_ms(win)
    still_cpu = time.process_time() - cpu
    mesh = mapper.GetMesh()
    stages = [mesh.GetStageSeconds(s) * 1000.0 for s in range(mesh.NUMBER_OF_STAGES)]
    times = []
    for _ in range(frames):
        ren.GetActiveCamera().Azimuth(360.0 / frames)
        times.append(_render_ms(win))
    return dict(n=n, tets=int(mesh.GetNumberOfTets()), points=int(mesh.GetNumberOfPoints()),
                size=size, grid_bytes=grid_bytes, rss_before=rss_before, peak=_vm("VmHWM"),
                first_frame_ms=first, prepare_ms=prepare,
                build_wall_ms=1000.0 * build_wall, build_cpu_ms=1000.0 * build_cpu,
                first_cpu_ms=1000.0 * first_cpu, still_ms=still, still_cpu_ms=1000.0 * still_cpu, stage_ms=stages, frame_ms=times,
                gpu_bytes=int(mapper.GetGPUMemoryBytes()), builds=mesh.GetNumberOfBuilds(),
                error=mapper.GetLastInputError())


def worker_timeseries(data_dir, size, frames):
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkRenderingCore import vtkVolume
    from .scenes import load_dataset, set_camera
    from .window import import_rendering, open_window
    from .. import mappers
    import_rendering()
    data = load_dataset(data_dir, "lox")
    prop = _property(data)
    array = data.GetPointData().GetScalars()
    values = vtk_to_numpy(array)
    base = values.copy()
    lo, hi = float(base.min()), float(base.max())
    steps = [np.clip(base * (1.0 + 0.25 * math.sin(0.7 * k)), lo, hi).astype(values.dtype)
             for k in range(frames)]
    rows = {}
    wins = {}
    for name in ("raycast", "projection", "vtk-pt"):
        win, ren = open_window(size)
        mapper, _ = mappers.new_mapper(name)
        mapper.SetInputData(data)
        vol = vtkVolume()
        vol.SetMapper(mapper)
        vol.SetProperty(prop)
        ren.AddVolume(vol)
        set_camera(ren.GetActiveCamera(), data, "oblique")
        win.Render()
        wins[name] = (win, mapper)
        rows[name] = dict(still=[], series=[])
    for k in range(frames):
        for name, (win, mapper) in wins.items():
            values[:] = base
            array.Modified()
            win.Render()  # back to the first step, not timed
            rows[name]["still"].append(_render_ms(win))
            values[:] = steps[k]
            array.Modified()
            rows[name]["series"].append(_render_ms(win))
    values[:] = base
    array.Modified()
    mesh = wins["raycast"][1].GetMesh()
    return dict(size=size, tets=int(mesh.GetNumberOfTets()), builds=mesh.GetNumberOfBuilds(),
                builds_projection=wins["projection"][1].GetMesh().GetNumberOfBuilds(),
                rows=rows)


def _median(xs):
    xs = sorted(xs)
    return xs[len(xs) // 2] if xs else float("nan")


def _slope(xs, ys):
    lx = [math.log(x) for x in xs]
    ly = [math.log(y) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    den = sum((a - mx) ** 2 for a in lx)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / den if den else float("nan")


def _child(args):
    cmd = [sys.executable, "-m", "tetvolume.bench.bigmesh", "--worker"] + args
    out = subprocess.run(cmd, stdout=subprocess.PIPE, check=False, text=True)
    lines = [line for line in out.stdout.splitlines() if line.startswith("{")]
    if out.returncode != 0 or not lines:
        raise RuntimeError("child %s failed (exit %d)" % (" ".join(args), out.returncode))
    return json.loads(lines[-1])


STAGES = ["PrepareGrid", "ReadPoints", "GatherTets", "Adjacency", "HullFaces"]


def bigmesh_table(results):
    mb = 1024.0 * 1024.0
    nan = float("nan")
    lines = ["| grid | tets | mesh stages ms (%s) | mesh alone: wall s, CPU s (CPU us/tet) | preparation + upload s | us/tet | CPU s: first frame - still frame (us/tet) | first frame s | frame ms median "
             "[min-max] | peak MB | grid MB | peak / grid |" % " / ".join(STAGES),
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        f = r["frame_ms"]
        extra = r.get("first_cpu_ms", nan) - r.get("still_cpu_ms", nan)
        lines.append("| %d^3 | %d | %s | %.2f, %.2f (%.3f) | %.2f | %.3f | %.2f (%.3f) | %.2f | "
                     "%.0f [%.0f-%.0f] "
                     "| %.0f | %.0f | %.2f |"
                     % (r["n"], r["tets"], " / ".join("%.0f" % s for s in r["stage_ms"]),
                        r.get("build_wall_ms", nan) / 1000.0, r.get("build_cpu_ms", nan) / 1000.0,
                        1000.0 * r.get("build_cpu_ms", nan) / r["tets"],
            r["prepare_ms"] / 1000.0, 1000.0 * r["prepare_ms"] / r["tets"],
            extra / 1000.0, 1000.0 * extra / r["tets"],
            r["first_frame_ms"] / 1000.0,
            _median(f), min(f), max(f), r["peak"] / mb, r["grid_bytes"] / mb,
            r["peak"] / r["grid_bytes"]))
    if len(results) >= 2:
        tets = [r["tets"] for r in results]
        lines.append("")
        lines.append("Slopes against the tet count (log-log, least squares): first frame %.2f, "
                     "preparation + upload %.2f, frame time %.2f, peak memory %.2f." % (
                         _slope(tets, [r["first_frame_ms"] for r in results]),
                         _slope(tets, [r["prepare_ms"] for r in results]),
                         _slope(tets, [_median(r["frame_ms"]) for r in results]),
                         _slope(tets, [r["peak"] for r in results])))
    return "\n".join(lines)


def bigmesh_plot(results, path):
    """The log-log plot of the big-mesh rows: seconds and GB against tets."""
    from .plots import _pyplot
    plt = _pyplot()
    tets = [r["tets"] for r in results]
    series = [("first frame (s)", [r["first_frame_ms"] / 1000.0 for r in results]),
              ("preparation + upload (s)", [r["prepare_ms"] / 1000.0 for r in results]),
              ("frame (s, median)", [_median(r["frame_ms"]) / 1000.0 for r in results]),
              ("peak memory (GB)", [r["peak"] / 2.0 ** 30 for r in results]),
              ("grid (GB)", [r["grid_bytes"] / 2.0 ** 30 for r in results])]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for label, ys in series:
        ax.loglog(tets, ys, marker="o", label="%s, slope %.2f" % (label, _slope(tets, ys)))
    ax.set_xlabel("tets")
    ax.set_title("Ray caster, n^3 grids split into tets, 512x512 (llvmpipe, loaded 2-core VM)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def timeseries_table(r):
    lines = ["| mapper | still frame ms median [min-max] | new scalars each frame ms median "
             "[min-max] | x VTK PT speed (new scalars) |", "|---|---|---|---|"]
    pt = _median(r["rows"]["vtk-pt"]["series"])
    for name, row in r["rows"].items():
        s, t = row["still"], row["series"]
        lines.append("| %s | %.0f [%.0f-%.0f] | %.0f [%.0f-%.0f] | %.2f |" % (
            name, _median(s), min(s), max(s), _median(t), min(t), max(t), pt / _median(t)))
    lines.append("")
    lines.append("Mesh builds over the run (one window each, %d frames with new scalars): "
                 "ray caster %d, cell projection %d." % (
                     len(r["rows"]["raycast"]["series"]), r["builds"], r["builds_projection"]))
    return "\n".join(lines)


def _write(out, results):
    """Print the tables; with `out`, also write them, the JSON and the plot there."""
    text = []
    if results.get("bigmesh"):
        text.append(bigmesh_table(results["bigmesh"]))
    if results.get("timeseries"):
        text.append(timeseries_table(results["timeseries"]))
    print("\n\n".join(text))
    if not out:
        return
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "bigmesh.json"), "w") as f:
        json.dump(results, f, indent=1)
    with open(os.path.join(out, "BIGMESH.md"), "w") as f:
        f.write("\n\n".join(text) + "\n")
    if len(results.get("bigmesh", [])) >= 2:
        bigmesh_plot(results["bigmesh"], os.path.join(out, "bigmesh.png"))


def main(argv=None):
    p = argparse.ArgumentParser(prog="python -m tetvolume.bench.bigmesh", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--grids", default="47,70,100,130,160",
                   help="comma-separated n of the n^3 grids (5 n^3 tets each; default "
                        "0.5M to 20.5M tets)")
    p.add_argument("--size", type=int, default=512, help="window size (square)")
    p.add_argument("--frames", type=int, default=5, help="frames after the first")
    p.add_argument("--data", default=os.environ.get("TETVOLUME_DATA_DIR", "Data"))
    p.add_argument("--no-timeseries", action="store_true")
    p.add_argument("--no-bigmesh", action="store_true")
    p.add_argument("--out", help="also write the tables and JSON into this folder")
    p.add_argument("--report-only", action="store_true",
                   help="render nothing: rewrite the tables and the plot from the "
                        "bigmesh.json already in --out")
    p.add_argument("--worker", nargs="+", help=argparse.SUPPRESS)
    a = p.parse_args(argv)
    if a.report_only:
        with open(os.path.join(a.out, "bigmesh.json")) as f:
            results = json.load(f)
        _write(a.out, results)
        return 0
    if a.worker:
        kind = a.worker[0]
        if kind == "bigmesh":
            r = worker_bigmesh(int(a.worker[1]), a.size, a.frames)
        else:
            r = worker_timeseries(a.data, a.size, a.frames)
        print(json.dumps(r))
        return 0
    results = {}
    if not a.no_bigmesh:
        big = []
        for n in [int(x) for x in a.grids.split(",") if x]:
            big.append(_child(["bigmesh", str(n), "--size", str(a.size),
                               "--frames", str(a.frames)]))
            print(json.dumps(big[-1]), file=sys.stderr)
        results["bigmesh"] = big
    if not a.no_timeseries:
        results["timeseries"] = _child(["timeseries", "--size", str(a.size), "--frames",
                                        str(a.frames), "--data", a.data])
    _write(a.out, results)
    return 0


if __name__ == "__main__":
    sys.exit(main())
