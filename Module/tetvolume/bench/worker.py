"""The benchmark's child process: renders the scenes of one spec and reports
each step as a JSON line.

A spec (written by :mod:`.runner`) names one dataset and either a mapper
(``kind: mapper``: each scene's first frame, an orbit, the sort's quality and
time, statistics and the accuracy image), the exact reference (``kind:
reference``), or nothing (``kind: glinfo``: the GL strings, which also tells
whether a window can be opened at all).  Events go to the spec's progress
file: ``loaded``, ``warmup_start``/``warmup``, ``start``, ``tick`` (after
each frame, so the parent's timeout is per step), ``result``, ``glinfo``.
"""

import json
import os
import signal
import sys
import time

from .. import mappers
from .._vtkutil import captured_vtk_messages
from . import window
from .measure import parse_capabilities, summarize
from .scenes import load_dataset, make_property, set_camera

#: For tests: "segv:<mapper>:<scene>", "hang:...", "raise:..." and "nox:glinfo:glinfo"
#: (the display probe's child finds no X display), comma-separated.
FAULT_ENV = "TETVOLUME_BENCH_FAULT"
WARMUP_SIZE = 64


def check_fault(mapper, scene):
    """Crash, hang or raise where TETVOLUME_BENCH_FAULT says (the tests' faults)."""
    spec = os.environ.get(FAULT_ENV, "")
    for item in filter(None, spec.split(",")):
        parts = item.split(":")
        if len(parts) == 3 and parts[1] in (mapper, "*") and parts[2] in (scene, "*"):
            if parts[0] == "segv":
                os.kill(os.getpid(), signal.SIGSEGV)
            elif parts[0] == "hang":
                time.sleep(1e6)
            elif parts[0] == "raise":
                raise RuntimeError("injected fault")
            elif parts[0] == "nox":  # what VTK's X window says, then does
                print("ERROR: bad X server connection. DISPLAY=(injected). Aborting.",
                      file=sys.stderr, flush=True)
                os.abort()


def _timed_render(win):
    t0 = time.perf_counter()
    win.Render()
    win.WaitForCompletion()
    return 1000.0 * (time.perf_counter() - t0)


def _drain_sort(sort):
    """Time InitTraversal() + all GetNextCells(); returns (ms, ids returned)."""
    t0 = time.perf_counter()
    sort.InitTraversal()
    n = 0
    while True:
        cells = sort.GetNextCells()
        if cells is None:
            break
        n += cells.GetNumberOfTuples()
    return 1000.0 * (time.perf_counter() - t0), n


class Worker:
    """Renders scenes in the process's one window (opening several X windows
    one after another in a process can fail with VTK 9.1)."""

    def __init__(self, spec, emit):
        self.spec = spec
        self.emit = emit
        self.tv = window.import_rendering()
        self.win = None

    def tick(self, size):
        self.emit(event="tick", size=size)

    def scene_window(self, size):
        """The window at size x size, with a new renderer."""
        if self.win is None:
            self.win = window.open_window(size)[0]
        self.win.SetSize(size, size)
        return self.win, window.new_renderer(self.win)

    def add_volume(self, ren, name, data, prop):
        from vtkmodules.vtkRenderingCore import vtkVolume
        mapper, sort = mappers.new_mapper(name)
        if mappers.MAPPERS[name].ours:
            mapper.CollectStatisticsOff()
        mapper.SetInputData(data)
        vol = vtkVolume()
        vol.SetMapper(mapper)
        vol.SetProperty(prop)
        ren.AddVolume(vol)
        return vol, mapper, sort

    def warmup(self, name, data, prop):
        """The first frame of this mapper class in the new GL context, in a small
        window with the oblique camera: shader compilation (also of variants that
        depend on the mesh), GL set-up and a first mesh preparation, so that each
        scene's first frame measures a fresh mapper on this data, not the context."""
        win, ren = self.scene_window(WARMUP_SIZE)
        _timed_render(win)
        vol, mapper, _ = self.add_volume(ren, name, data, prop)
        set_camera(ren.GetActiveCamera(), data, "oblique")
        try:
            ms = _timed_render(win)
        finally:
            ren.RemoveVolume(vol)
            mapper.ReleaseGraphicsResources(win)
            win.RemoveRenderer(ren)
        return dict(ms=ms, size=WARMUP_SIZE, camera="oblique")

    def mapper_scene(self, name, data, prop, scene):
        win, ren = self.scene_window(scene["size"])
        _timed_render(win)  # the GL context exists before the clock starts
        vol, mapper, sort = self.add_volume(ren, name, data, prop)
        try:
            with captured_vtk_messages(echo=True) as msgs:
                row = self._measure(name, data, scene, win, ren, mapper, sort)
            errors = [e[:400] for e in msgs.errors()]
            row["vtk_errors"] = errors
            row["vtk_warnings"] = [w[:400] for w in msgs.warnings()]
            row["status"] = "error" if (errors or row.get("input_error")) else "ok"
            if row["status"] == "error":
                row["reason"] = (row.get("input_error") or errors[0])[:300]
            return row
        finally:
            ren.RemoveVolume(vol)
            mapper.ReleaseGraphicsResources(win)
            win.RemoveRenderer(ren)

    def _measure(self, name, data, scene, win, ren, mapper, sort):
        size, camera, frames = scene["size"], scene["camera"], self.spec["frames"]
        ours = mappers.MAPPERS[name].ours
        cam = ren.GetActiveCamera()
        set_camera(cam, data, camera)
        row = dict(first_frame_ms=_timed_render(win), frame_ms=[], window_size=[size, size])
        self.tick(size)
        row["image"] = self.save(win, "%s__%s.png" % (name, scene["id"]))
        if ours:
            row["gpu_bytes"] = int(mapper.GetGPUMemoryBytes())
            row["gpu_bytes_per_tet"] = float(mapper.GetGPUBytesPerTet())
            row["bytes_uploaded_first_frame"] = int(mapper.GetLastBytesUploaded())
            row["mapper_first_frame_ms"] = float(mapper.GetLastFrameMilliseconds())
            if mapper.GetLastInputError():
                row["input_error"] = mapper.GetLastInputError()
        if sort is not None:
            row["sort"] = self.grade_sort(sort)
            self.tick(size)

        # The orbit.
        step = 360.0 / frames
        mapper_ms, uploads, passes, sort_internal = [], [], [], []
        mpvonc = sort is not None and sort.IsA("vtkMPVONCVisibilitySort")
        for _ in range(frames):
            cam.Azimuth(step)
            row["frame_ms"].append(_timed_render(win))
            self.tick(size)
            if ours:
                mapper_ms.append(float(mapper.GetLastFrameMilliseconds()))
                uploads.append(int(mapper.GetLastBytesUploaded()))
                passes.append(int(mapper.GetLastPasses()))
            if mpvonc:
                sort_internal.append(1000.0 * sort.GetLastSortTime())
        row["frame_stats"] = summarize(row["frame_ms"])
        if ours:
            row["mapper_frame_ms"] = summarize(mapper_ms)
            row["bytes_uploaded_per_frame"] = summarize(uploads)
            row["passes"] = summarize(passes)
        if sort is not None and "error" not in row["sort"]:
            if sort_internal:
                row["sort"]["sort_internal_ms"] = summarize(sort_internal)
            self.time_sort(sort, cam, step, min(frames, 4), row["sort"])

        # Untimed: statistics of the first camera (ours), then the accuracy image.
        set_camera(cam, data, camera)
        if ours:
            mapper.CollectStatisticsOn()
            _timed_render(win)
            self.tick(size)
            row["tets_visited_first_camera"] = int(mapper.GetLastTetsVisited())
            row["passes_first_camera"] = int(mapper.GetLastPasses())
            if hasattr(mapper, "GetLastPeelLimitReached"):
                row["peel_limit_reached"] = bool(mapper.GetLastPeelLimitReached())
            mapper.CollectStatisticsOff()
        ref = scene["ref_size"]
        if ref != size:
            win.SetSize(ref, ref)
            set_camera(cam, data, camera)
            _timed_render(win)
            self.tick(size)
            row["accuracy_image"] = self.save(win, "%s__%s__at%d.png" % (name, scene["id"], ref))
        else:
            row["accuracy_image"] = row["image"]
        return row

    def grade_sort(self, sort):
        """The sort's quality at the current camera: face-order violations."""
        s = dict(sort_class=sort.GetClassName())
        try:
            if sort.IsA("vtkMPVONCVisibilitySort"):
                s["order_violations"] = int(sort.CountOrderViolations())
                s["cycles_broken"] = int(sort.GetNumberOfCyclesBroken())
                s["roots"] = int(sort.GetNumberOfRoots())
                s["first_sort_internal_ms"] = 1000.0 * sort.GetLastSortTime()
                s["mesh_build_ms"] = 1000.0 * sort.GetLastBuildTime()
                mesh = sort.GetTetMesh()
            else:
                grader = self.tv.vtkMPVONCVisibilitySort()
                s["order_violations"] = int(grader.CountOrderViolations(sort))
                s["graded_by"] = "vtkMPVONCVisibilitySort.CountOrderViolations(other)"
                mesh = grader.GetTetMesh()
            if mesh is not None:
                s["interior_faces"] = int((4 * mesh.GetNumberOfTets()
                                           - mesh.GetNumberOfBoundaryFaces()) // 2)
        except Exception as exc:  # noqa: BLE001 - recorded, not fatal
            s["error"] = "%s: %s" % (type(exc).__name__, exc)
        return s

    def time_sort(self, sort, cam, step, n, s):
        """Stand-alone sort timing at n orbit positions (untimed frames)."""
        times = []
        try:
            for _ in range(n):
                cam.Azimuth(step)
                ms, ids = _drain_sort(sort)
                times.append(ms)
                s["ids_returned"] = ids
            s["sort_ms"] = summarize(times)
        except Exception as exc:  # noqa: BLE001
            s["error"] = "%s: %s" % (type(exc).__name__, exc)

    def reference_scene(self, data, prop, scene):
        from vtkmodules.vtkCommonDataModel import vtkImageData
        from vtkmodules.vtkRenderingCore import vtkCamera

        from ..images import write_image
        cam = vtkCamera()
        set_camera(cam, data, scene["camera"])
        ref = self.tv.vtkTetVolumeReference()
        ref.SetInputData(data)
        ref.SetProperty(prop)
        ref.SetCamera(cam)
        ref.SetSize(scene["size"], scene["size"])
        ref.SetOpacityConvention(0)
        t0 = time.perf_counter()
        ok = ref.Render()
        seconds = time.perf_counter() - t0
        if not ok:
            return dict(status="error", reason="vtkTetVolumeReference.Render() failed",
                        seconds=seconds)
        rgb = vtkImageData()
        self.tv.vtkTetVolumeReference.CompositeOverBackground(ref.GetOutput(), [0.0, 0.0, 0.0],
                                                              rgb)
        name = "reference__%s-%d-%s.png" % (self.spec["dataset"], scene["size"], scene["camera"])
        path = os.path.join(self.spec["images"], name)
        write_image(path, window.image_data_rgb(rgb))
        return dict(status="ok", seconds=seconds, segments=int(ref.GetLastRenderSegments()),
                    image=os.path.relpath(path, self.spec["out"]))

    def save(self, win, name):
        path = os.path.join(self.spec["images"], name)
        window.save_frame(win, path)
        return os.path.relpath(path, self.spec["out"])

    def glinfo(self):
        check_fault("glinfo", "glinfo")
        win, _ = window.open_window(64)
        _timed_render(win)
        gl = parse_capabilities(win.ReportCapabilities() or "")
        gl["window_class"] = win.GetClassName()
        gl["wait_for_completion"] = hasattr(win, "WaitForCompletion")
        self.emit(event="glinfo", gl=gl)
        win.Finalize()

    def run(self):
        spec = self.spec
        if spec["kind"] == "glinfo":
            self.glinfo()
            return 0
        t0 = time.perf_counter()
        data = load_dataset(spec["data_dir"], spec["dataset"])
        prop = make_property(data, spec["dataset"])
        scalars = data.GetPointData().GetScalars()
        self.emit(event="loaded", seconds=time.perf_counter() - t0,
                  points=data.GetNumberOfPoints(), cells=data.GetNumberOfCells(),
                  scalars=scalars.GetName(), range=list(scalars.GetRange()),
                  nan_scalars=_count_nonfinite(scalars))
        if spec["kind"] == "mapper" and spec.get("warmup") and spec["scenes"]:
            self.emit(event="warmup_start")
            try:
                self.emit(event="warmup", **self.warmup(spec["mapper"], data, prop))
            except Exception as exc:  # noqa: BLE001 - the scenes still run
                self.emit(event="warmup", error="%s: %s" % (type(exc).__name__, exc))
        for scene in spec["scenes"]:
            self.emit(event="start", scene=scene["id"])
            check_fault(spec["mapper"], scene["id"])
            try:
                if spec["kind"] == "reference":
                    row = self.reference_scene(data, prop, scene)
                else:
                    row = self.mapper_scene(spec["mapper"], data, prop, scene)
            except Exception as exc:  # noqa: BLE001 - a Python error is a row too
                import traceback
                row = dict(status="error", reason="%s: %s" % (type(exc).__name__, exc),
                           traceback=traceback.format_exc()[-2000:])
            row["peak_rss_mib"] = _peak_rss_mib()
            self.emit(event="result", scene=scene["id"], row=row)
        return 0


def _count_nonfinite(array):
    try:
        import numpy as np
        from vtkmodules.util.numpy_support import vtk_to_numpy
        return int(np.count_nonzero(~np.isfinite(vtk_to_numpy(array))))
    except Exception:  # noqa: BLE001
        return None


def _peak_rss_mib():
    import resource
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def main(spec_path):
    """Run the spec at spec_path (``python -m tetvolume.bench --worker SPEC``)."""
    with open(spec_path) as f:
        spec = json.load(f)
    with open(spec["progress"], "a", buffering=1) as progress:
        def emit(**obj):
            progress.write(json.dumps(obj) + "\n")
            progress.flush()
        return Worker(spec, emit).run()
