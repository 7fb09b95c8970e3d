"""``tetvolume bench``: render a fixed set of scenes with every mapper and
measure speed, memory, visibility-sort quality and accuracy.

Usage::

    tetvolume bench --data Data --out out/bench            # the full run
    tetvolume bench --data Data --out out/bench --quick    # CI-sized
    python -m tetvolume.bench --data Data --out out/bench --datasets lox --sizes 512

What it does
------------
Scenes: each dataset of :data:`DATASETS` at each size (square windows) with
each camera of :data:`CAMERAS` (an oblique perspective view, a parallel view
and a perspective close-up whose near plane cuts the mesh), one fixed
transfer function per dataset (:data:`TRANSFER_FUNCTIONS`).

Mappers (:data:`MAPPERS`): ours (vtkGPUTetraRayCastMapper, and
vtkGPUCellProjectionMapper with its MPVONC sort when this build has the
class), vtkProjectedTetrahedraMapper with its default vtkCellCenterDepthSort
and with our vtkMPVONCVisibilitySort, vtkUnstructuredGridVolumeZSweepMapper
and vtkUnstructuredGridVolumeRayCastMapper (Bunyk), both with
vtkUnstructuredGridPartialPreIntegration.

Every (mapper, dataset, size) runs in a child process (this module in
worker mode, given a JSON spec, reporting JSON lines), so a mapper that
segfaults, aborts or hangs on a scene becomes a row saying so
(``crashed (SIGSEGV)``, ``timeout``) and the remaining scenes go on in a
fresh child.  The children report every frame; once a mapper drew a frame of
a dataset, a step may take at most TIMEOUT_FACTOR times its slowest one
(scaled by pixel count, at least MIN_TIMEOUT seconds), so a hang costs
little.

Run time: SKIP_RULES leaves out what is known to take far too long (ZSweep
on the two large meshes, both CPU mappers above 512x512), and the full run
has a time budget (``--budget-minutes``, 25 by default): the sizes up to 512
run first (GPU-side mappers, then the CPU ones), then the larger sizes from
the smallest mesh up; a task that would overrun the budget, judged from the
same mapper and dataset at a smaller size, becomes ``skipped (time budget)``
rows that say so.

Per mapper and scene:

* ``first_frame_ms``: wall clock of the first ``Render()`` of a fresh mapper
  until the GL work finished (``vtkRenderWindow.WaitForCompletion()``, i.e.
  glFinish): mesh preparation, sort, uploads and the frame.  Each child first
  draws the dataset once with another mapper of the same class in a 64x64
  window (``cold_start_ms``: shader compilation, Mesa's on-disk shader cache
  may make that warm, GL set-up and a mesh preparation), so that every
  scene's first frame is measured in the same state.
* ``frame_ms``: each frame of an orbit after it (the camera goes around the
  focal point in ``--frames`` equal azimuth steps), wall clock of
  ``Render()`` + ``WaitForCompletion()``: sort, uploads, drawing and the
  window's own work, everything a user waits for.  Median, min, max and
  quartiles.  Our mappers' own ``GetLastFrameMilliseconds()`` (CPU-side,
  without waiting for the GPU) is reported beside it.  Our mappers render the
  timed frames with ``CollectStatistics`` off (it reads back one float per
  pixel); one extra untimed frame with it on gives the tets visited.
* ``speedup_vs_vtk_pt``: median frame time of vtkProjectedTetrahedraMapper
  (default sort) divided by this mapper's, same scene, same run (>1: faster).
* GPU bytes per tet and bytes uploaded per frame: ours report them
  (``GetGPUBytesPerTet``, ``GetLastBytesUploaded``); VTK's mappers are not
  instrumented, so these are ``null`` (n/a), not estimates.
* Sorts: ``sort_ms`` is the wall clock of the mapper's visibility sort's
  ``InitTraversal()`` plus draining all ``GetNextCells()`` batches, measured
  outside the timed frames at the orbit's camera positions (median), the
  same way for vtkCellCenterDepthSort and MPVONC; MPVONC's own
  ``GetLastSortTime()`` during the frames is ``sort_internal_ms``.
  ``order_violations``: interior faces whose two tets the sort orders against
  the face plane, at the first camera (MPVONC: ``CountOrderViolations()``;
  cell-centre sort: graded by a vtkMPVONCVisibilitySort,
  ``CountOrderViolations(cellCenterSort)``).
* Accuracy: PSNR (dB over RGB, 255 peak, 99 for identical images), max and
  RMS error against the exact CPU reference (vtkTetVolumeReference, double
  precision) of the first camera, both composited over black.  The
  reference is rendered at ``min(size, --reference-size)``; when that is
  smaller than the scene, the mapper renders the same camera once more at
  the reference size for the comparison (``accuracy.compared_at``).  ZSweep
  and Bunyk are measured like every other mapper, never used as reference.

Output in ``--out``: ``results.json`` (everything, with machine and GL
strings), ``BENCHMARKS.md`` (tables), ``frame_times.png``, ``psnr.png``,
``contact_sheet.png`` (one row per scene, reference first, one column per
mapper) and ``images/`` (every image), ``work/`` (specs and child logs).
"""

import argparse
import datetime
import json
import math
import os
import platform
import signal
import subprocess
import sys
import time
from collections import OrderedDict

try:
    from .errors import InputError, TetVolumeError
except ImportError:  # pragma: no cover - the errors module is another engineer's
    class TetVolumeError(RuntimeError):
        pass

    class InputError(TetVolumeError, ValueError):
        pass


SCHEMA_VERSION = 1

# ---------------------------------------------------------------------------
# What is benchmarked
# ---------------------------------------------------------------------------

#: The datasets, loaded as Testing/Cxx/TetVolumeTestUtilities.cxx loads them.
DATASETS = OrderedDict([
    ("lox", dict(title="LOX post", format="plot3d",
                 files=["lox-post/postxyz.bin", "lox-post/postq.bin"], function=153,
                 scalars="VelocityMagnitude (PLOT3D function 153), block 0, "
                         "vtkDataSetTriangleFilter TetrahedraOnlyOn")),
    ("bluntfin", dict(title="Blunt Fin", format="plot3d",
                      files=["blunt-fin/bluntfinxyz.bin", "blunt-fin/bluntfinq.bin"],
                      function=100,
                      scalars="Density (PLOT3D function 100), block 0, "
                              "vtkDataSetTriangleFilter TetrahedraOnlyOn")),
    ("spx", dict(title="SPX", format="legacy", files=["spx/spx.vtk"], scalars="scalars")),
    ("post", dict(title="post.vtk", format="legacy", files=["small/post.vtk"],
                  scalars="Pressure")),
    ("tetra", dict(title="tetraMesh.vtk", format="legacy", files=["small/tetraMesh.vtk"],
                   scalars="scalars")),
    ("torus", dict(title="torus.vtu", format="xml", files=["generated/torus.vtu"],
                   scalars="field")),
])

QUICK_DATASETS = ["post", "tetra"]

# The transfer function of the C++ tests (MakeProperty in
# Testing/Cxx/TetVolumeTestUtilities.cxx): node positions are fractions of
# the dataset's scalar range.  A five-node colour map, and three opacity
# peaks whose interior nodes are not colour nodes.  Scalar opacity unit
# distance: the bounding-box diagonal / 10.  No shading, linear interpolation.
_TEST_COLOR_NODES = [  # (fraction, r, g, b)
    (0.0, 0.05, 0.15, 0.6), (0.25, 0.0, 0.7, 0.9), (0.5, 0.2, 0.85, 0.2),
    (0.75, 1.0, 0.85, 0.1), (1.0, 0.9, 0.1, 0.05)]
_TEST_OPACITY_NODES = [  # (fraction, opacity)
    (0.0, 0.0), (0.12, 0.0), (0.2, 0.5), (0.28, 0.0), (0.42, 0.02), (0.55, 0.7),
    (0.62, 0.05), (0.8, 0.1), (0.88, 0.9), (0.95, 0.3), (1.0, 0.4)]

#: One fixed transfer function per dataset (the tests' choice for all of them,
#: so that the benchmark's images match the test images).
TRANSFER_FUNCTIONS = OrderedDict(
    (name, dict(color=_TEST_COLOR_NODES, opacity=_TEST_OPACITY_NODES,
                unit_distance_fraction_of_diagonal=0.1))
    for name in DATASETS)

#: The cameras of TetVolumeTestUtilities.cxx SetCamera().
CAMERAS = OrderedDict([
    ("oblique", "perspective, 30 deg view angle, from direction (1, 0.55, 0.8) at 2.4 bounding "
                "radii, the whole mesh in view"),
    ("parallel", "parallel projection from the same direction, parallel scale 0.75 radius"),
    ("closeup", "perspective from 0.35 radius off the centre (inside the bounds), near plane at "
                "0.05 radius: the near plane cuts the mesh"),
])

#: The mappers, in table order.
MAPPERS = OrderedDict([
    ("raycast", dict(title="TetVolume ray cast", ours=True,
                     classes="tetvolume.vtkGPUTetraRayCastMapper")),
    ("cellproj", dict(title="TetVolume cell projection + MPVONC", ours=True,
                      classes="tetvolume.vtkGPUCellProjectionMapper (default "
                              "vtkMPVONCVisibilitySort)")),
    ("vtk-pt", dict(title="VTK PT (cell-centre sort)", ours=False,
                    classes="vtkProjectedTetrahedraMapper + default vtkCellCenterDepthSort")),
    ("vtk-pt-mpvonc", dict(title="VTK PT + MPVONC", ours=False,
                           classes="vtkProjectedTetrahedraMapper + "
                                   "tetvolume.vtkMPVONCVisibilitySort")),
    ("zsweep", dict(title="VTK ZSweep", ours=False,
                    classes="vtkUnstructuredGridVolumeZSweepMapper + "
                            "vtkUnstructuredGridPartialPreIntegration")),
    ("bunyk", dict(title="VTK Bunyk ray cast", ours=False,
                   classes="vtkUnstructuredGridVolumeRayCastMapper + "
                           "vtkUnstructuredGridPartialPreIntegration")),
])

BASELINE_MAPPER = "vtk-pt"

#: Scenes not run unless --no-skip, because a full run must stay within about
#: 25 minutes on a 2-core machine with Mesa llvmpipe.  In trial runs there
#: ZSweep took about 150-190 s per 512x512 frame on LOX post and about 57 s on
#: Blunt Fin; both CPU mappers scale with the pixel count.
SKIP_RULES = [
    dict(mapper="zsweep", min_size=513,
         reason="skipped: ZSweep (CPU) runs at 512x512 and below only, to keep the run "
                "short; --no-skip runs it"),
    dict(mapper="bunyk", min_size=513,
         reason="skipped: Bunyk (CPU) runs at 512x512 and below only, to keep the run "
                "short; --no-skip runs it"),
    dict(mapper="zsweep", min_tets=100000,
         reason="skipped: ZSweep (CPU) takes minutes per frame on meshes of over 100,000 tets "
                "(about 150-190 s per 512x512 frame on LOX post in a trial on this machine); "
                "--no-skip runs it"),
]

FULL_DEFAULTS = dict(datasets=list(DATASETS), sizes=[512, 1024], frames=8, timeout=420.0,
                     reference_size=512, jobs=1, budget_minutes=25.0, min_timeout=20.0)
# Quick runs check completeness, not speed: two children at a time.
QUICK_DEFAULTS = dict(datasets=QUICK_DATASETS, sizes=[256], frames=3, timeout=20.0,
                      reference_size=256, jobs=2, budget_minutes=0, min_timeout=10.0)

#: Mappers that render on the CPU (run after the others at each size).
CPU_MAPPERS = ("zsweep", "bunyk")
#: Sizes up to this run first; larger sizes are what a time budget cuts.
BUDGET_SMALL_SIZE = 512

#: The children report each frame.  Once a (mapper, dataset) pair has
#: reported one, each further step may take TIMEOUT_FACTOR times the slowest
#: step so far (scaled by pixel count), but at least MIN_TIMEOUT seconds and
#: at most --timeout: a hang (ZSweep with the camera inside the mesh runs for
#: minutes, then segfaults) costs little.
TIMEOUT_FACTOR = 4.0
MIN_TIMEOUT = 20.0  # quick: 10

# Tet counts, so skip rules can be applied before loading (checked by the
# worker against the real mesh; only the skip rules use these).
_KNOWN_TETS = dict(lox=513375, bluntfin=187395, spx=12936, post=8750, tetra=160, torus=5683)

FAULT_ENV = "TETVOLUME_BENCH_FAULT"  # for tests: "segv:<mapper>:<scene>" or "hang:..."


def scene_id(dataset, size, camera):
    return "%s-%d-%s" % (dataset, size, camera)


# ---------------------------------------------------------------------------
# Scene set-up shared by the workers (VTK imported lazily)
# ---------------------------------------------------------------------------

def load_dataset(data_dir, name):
    """The dataset `name` of DATASETS as a tets-only vtkUnstructuredGrid, with its
    point scalars active (as TetVolumeTestUtilities.cxx LoadDataset)."""
    info = DATASETS[name]
    paths = [os.path.join(data_dir, f) for f in info["files"]]
    for p in paths:
        if not os.path.isfile(p):
            raise InputError("dataset %s: %s not found" % (name, p))
    if info["format"] == "plot3d":
        from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter
        from vtkmodules.vtkIOParallel import vtkMultiBlockPLOT3DReader
        reader = vtkMultiBlockPLOT3DReader()
        reader.AutoDetectFormatOn()
        reader.SetXYZFileName(paths[0])
        reader.SetQFileName(paths[1])
        reader.SetScalarFunctionNumber(info["function"])
        reader.Update()
        block = reader.GetOutput().GetBlock(0)
        split = vtkDataSetTriangleFilter()
        split.SetInputData(block)
        split.TetrahedraOnlyOn()
        split.Update()
        data = split.GetOutput()
    elif info["format"] == "legacy":
        from vtkmodules.vtkIOLegacy import vtkUnstructuredGridReader
        reader = vtkUnstructuredGridReader()
        reader.SetFileName(paths[0])
        reader.Update()
        data = reader.GetOutput()
    else:
        from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
        reader = vtkXMLUnstructuredGridReader()
        reader.SetFileName(paths[0])
        reader.Update()
        data = reader.GetOutput()
    pd = data.GetPointData()
    if pd.GetScalars() is None and pd.GetNumberOfArrays() > 0:
        pd.SetActiveScalars(pd.GetArrayName(0))
    if data.GetNumberOfCells() == 0 or pd.GetScalars() is None:
        raise InputError("dataset %s: no cells or no point scalars" % name)
    return data


def make_property(data, name):
    """The fixed vtkVolumeProperty of dataset `name` (TRANSFER_FUNCTIONS)."""
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
    from vtkmodules.vtkRenderingCore import vtkColorTransferFunction, vtkVolumeProperty
    tf = TRANSFER_FUNCTIONS[name]
    lo, hi = data.GetPointData().GetScalars().GetRange()
    span = hi - lo if hi > lo else 1.0
    color = vtkColorTransferFunction()
    for f, r, g, b in tf["color"]:
        color.AddRGBPoint(lo + f * span, r, g, b)
    opacity = vtkPiecewiseFunction()
    for f, a in tf["opacity"]:
        opacity.AddPoint(lo + f * span, a)
    prop = vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(tf["unit_distance_fraction_of_diagonal"] * data.GetLength())
    prop.ShadeOff()
    prop.SetInterpolationTypeToLinear()
    return prop


def set_camera(camera, data, kind):
    """TetVolumeTestUtilities.cxx SetCamera(): kind is a key of CAMERAS."""
    b = data.GetBounds()
    c = [0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])]
    radius = 0.5 * data.GetLength()
    d = [1.0, 0.55, 0.8]
    n = math.sqrt(sum(x * x for x in d))
    d = [x / n for x in d]
    camera.SetFocalPoint(c)
    camera.SetViewUp(0, 0, 1)
    camera.SetViewAngle(30.0)
    dist = 0.35 * radius if kind == "closeup" else 2.4 * radius
    camera.SetParallelProjection(kind == "parallel")
    camera.SetPosition(c[0] + dist * d[0], c[1] + dist * d[1], c[2] + dist * d[2])
    camera.SetParallelScale(0.75 * radius)
    if kind == "closeup":
        camera.SetClippingRange(0.05 * radius, dist + 1.1 * radius)
    else:
        camera.SetClippingRange(dist - 1.05 * radius, dist + 1.05 * radius)


# ---------------------------------------------------------------------------
# Small helpers
# ---------------------------------------------------------------------------

def _percentile(sorted_values, q):
    if not sorted_values:
        return None
    pos = (len(sorted_values) - 1) * q
    lo = int(math.floor(pos))
    hi = min(lo + 1, len(sorted_values) - 1)
    return sorted_values[lo] + (sorted_values[hi] - sorted_values[lo]) * (pos - lo)


def summarize(values):
    """Median, min, max and quartiles of a list (None entries ignored)."""
    v = sorted(x for x in values if x is not None)
    if not v:
        return dict(median=None, min=None, max=None, q1=None, q3=None, n=0)
    return dict(median=_percentile(v, 0.5), min=v[0], max=v[-1], q1=_percentile(v, 0.25),
                q3=_percentile(v, 0.75), n=len(v))


def compare_rgb(a, b):
    """PSNR (dB, RGB, 255 peak, 99 when identical), max and RMS error of two
    uint8 images (h, w, >=3) of the same size, as CompareImages in the C++ tests."""
    import numpy as np
    if a.shape[:2] != b.shape[:2]:
        raise ValueError("image sizes differ: %s and %s" % (a.shape, b.shape))
    d = a[..., :3].astype(np.float64) - b[..., :3].astype(np.float64)
    mse = float(np.mean(d * d))
    return dict(psnr=(10.0 * math.log10(255.0 * 255.0 / mse) if mse > 0 else 99.0),
                max_error=float(np.max(np.abs(d))) if d.size else 0.0,
                rmse=math.sqrt(mse))


def read_png(path):
    """A PNG as a uint8 array (rows top to bottom)."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    img = reader.GetOutput()
    w, h, _ = img.GetDimensions()
    scalars = img.GetPointData().GetScalars()
    if scalars is None or w * h == 0:
        raise ValueError("cannot read %s" % path)
    arr = vtk_to_numpy(scalars).reshape(h, w, -1)
    return np.ascontiguousarray(arr[::-1])


def parse_capabilities(text):
    """GL vendor, renderer and version from vtkRenderWindow.ReportCapabilities()."""
    out = {}
    keys = {"OpenGL vendor string:": "vendor", "OpenGL renderer string:": "renderer",
            "OpenGL version string:": "version"}
    for line in (text or "").splitlines():
        for k, name in keys.items():
            if line.strip().startswith(k):
                out[name] = line.split(":", 1)[1].strip()
    return out


def machine_info():
    info = dict(hostname=platform.node(), platform=platform.platform(),
                python=platform.python_version(), cores=os.cpu_count())
    cpu = None
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    info["cpu_model"] = cpu or platform.processor() or "unknown"
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemTotal:"):
                    info["memory_gib"] = round(int(line.split()[1]) / 1048576.0, 1)
    except OSError:
        pass
    try:
        info["load_average_at_start"] = list(os.getloadavg())
    except OSError:
        pass
    try:
        from vtkmodules.vtkCommonCore import vtkVersion
        info["vtk"] = vtkVersion.GetVTKVersion()
    except ImportError:
        pass
    try:
        import numpy
        info["numpy"] = numpy.__version__
    except ImportError:
        pass
    return info


def _signal_name(rc):
    try:
        return signal.Signals(-rc).name
    except (ValueError, AttributeError):
        return "signal %d" % -rc


def _tail(path, n=1500):
    try:
        with open(path, "rb") as f:
            f.seek(0, 2)
            size = f.tell()
            f.seek(max(0, size - n))
            return f.read().decode("utf-8", "replace")
    except OSError:
        return ""


# ---------------------------------------------------------------------------
# Worker side (child processes)
# ---------------------------------------------------------------------------

class _Messages:
    """Collects VTK's error and warning output (vtkStringOutputWindow)."""

    def __init__(self):
        from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow
        self.window = vtkStringOutputWindow()
        vtkOutputWindow.SetInstance(self.window)
        self.offset = 0

    def take(self):
        text = self.window.GetOutput() or ""
        text, self.offset = text[self.offset:], len(text)
        errors, warnings = [], []
        for block in text.split("\n\n"):
            block = block.strip()
            if not block:
                continue
            lines = block.splitlines()
            msg = " ".join(lines[1:]).strip() if len(lines) > 1 else lines[0]
            if block.startswith("ERROR"):
                errors.append(msg[:400])
            elif block.startswith("Warning") or block.startswith("Generic Warning"):
                warnings.append(msg[:400])
        return errors, warnings


def _import_vtk_rendering():
    # The OpenGL implementations must be registered before anything renders.
    import tetvolume  # noqa: F401  (registers OpenGL2 and VolumeOpenGL2)
    from vtkmodules import vtkRenderingOpenGL2  # noqa: F401
    from vtkmodules import vtkRenderingVolumeOpenGL2  # noqa: F401
    return tetvolume


def _make_window(size):
    from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow
    win = vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetMultiSamples(0)
    win.SetSize(size, size)
    ren = vtkRenderer()
    ren.SetBackground(0, 0, 0)
    win.AddRenderer(ren)
    return win, ren


def _grab(win, path):
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
    grab = vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetInputData(grab.GetOutput())
    writer.SetFileName(path)
    writer.Write()


def _make_mapper(name, tv):
    """A fresh mapper; returns (mapper, its visibility sort or None)."""
    from vtkmodules import vtkRenderingVolume as rv
    if name == "raycast":
        m = tv.vtkGPUTetraRayCastMapper()
        return m, None
    if name == "cellproj":
        m = tv.vtkGPUCellProjectionMapper()
        return m, m.GetMPVONCVisibilitySort()
    if name == "vtk-pt":
        m = rv.vtkProjectedTetrahedraMapper()
        return m, m.GetVisibilitySort()
    if name == "vtk-pt-mpvonc":
        m = rv.vtkProjectedTetrahedraMapper()
        s = tv.vtkMPVONCVisibilitySort()
        m.SetVisibilitySort(s)
        return m, s
    if name in ("zsweep", "bunyk"):
        m = (rv.vtkUnstructuredGridVolumeZSweepMapper() if name == "zsweep"
             else rv.vtkUnstructuredGridVolumeRayCastMapper())
        m.SetRayIntegrator(rv.vtkUnstructuredGridPartialPreIntegration())
        # Full resolution every frame: no automatic image-sample-distance
        # adjustment towards an allocated render time.
        m.AutoAdjustSampleDistancesOff()
        m.SetImageSampleDistance(1.0)
        return m, None
    raise ValueError("unknown mapper %r" % name)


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


def _check_fault(mapper, scene):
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


_WINDOW = []
_TICK = []


def _tick(size):
    """Tell the parent the worker is alive (each frame): its timeout is per step."""
    if _TICK:
        _TICK[0](size)


def _scene_window(size):
    """The worker's one render window (opening several X windows one after
    another in a process can fail with VTK 9.1), at size x size, with a new
    renderer."""
    from vtkmodules.vtkRenderingCore import vtkRenderer
    if not _WINDOW:
        _WINDOW.append(_make_window(size)[0])
    win = _WINDOW[0]
    win.GetRenderers().RemoveAllItems()
    win.SetSize(size, size)
    ren = vtkRenderer()
    ren.SetBackground(0, 0, 0)
    win.AddRenderer(ren)
    return win, ren


WARMUP_SIZE = 64


def _warmup(name, tv, data, prop):
    """The first frame of this mapper class in the worker's new GL context, on
    the dataset in a WARMUP_SIZE window with the oblique camera: shader
    compilation (also of variants that depend on the mesh), GL set-up and a
    first mesh preparation, so that each scene's first frame measures a fresh
    mapper on this data rather than the context."""
    from vtkmodules.vtkRenderingCore import vtkVolume
    win, ren = _scene_window(WARMUP_SIZE)
    win.Render()
    win.WaitForCompletion()
    mapper, _ = _make_mapper(name, tv)
    mapper.SetInputData(data)
    vol = vtkVolume()
    vol.SetMapper(mapper)
    vol.SetProperty(prop)
    ren.AddVolume(vol)
    set_camera(ren.GetActiveCamera(), data, "oblique")
    try:
        t0 = time.perf_counter()
        win.Render()
        win.WaitForCompletion()
        ms = 1000.0 * (time.perf_counter() - t0)
    finally:
        ren.RemoveVolume(vol)
        mapper.ReleaseGraphicsResources(win)
        win.RemoveRenderer(ren)
    return dict(ms=ms, size=WARMUP_SIZE, camera="oblique")


def _run_mapper_scene(name, tv, data, prop, scene, spec, msgs):
    win, ren = _scene_window(scene["size"])
    state = {}
    try:
        return _mapper_scene(name, tv, data, prop, scene, spec, msgs, win, ren, state)
    finally:
        if "volume" in state:
            ren.RemoveVolume(state["volume"])
            state["mapper"].ReleaseGraphicsResources(win)
        win.RemoveRenderer(ren)


def _mapper_scene(name, tv, data, prop, scene, spec, msgs, win, ren, state):
    from vtkmodules.vtkRenderingCore import vtkVolume
    size, cam_kind, frames = scene["size"], scene["camera"], spec["frames"]
    ours = MAPPERS[name]["ours"]
    row = dict(first_frame_ms=None, frame_ms=[], window_size=[size, size])
    win.Render()  # the GL context exists before the clock starts
    win.WaitForCompletion()
    mapper, sort = _make_mapper(name, tv)
    if ours:
        mapper.CollectStatisticsOff()
    mapper.SetInputData(data)
    vol = vtkVolume()
    vol.SetMapper(mapper)
    vol.SetProperty(prop)
    ren.AddVolume(vol)
    state.update(volume=vol, mapper=mapper)
    cam = ren.GetActiveCamera()
    set_camera(cam, data, cam_kind)
    msgs.take()

    # First frame: preparation included.
    t0 = time.perf_counter()
    win.Render()
    win.WaitForCompletion()
    row["first_frame_ms"] = 1000.0 * (time.perf_counter() - t0)
    _tick(size)
    img = os.path.join(spec["images"], "%s__%s.png" % (name, scene["id"]))
    _grab(win, img)
    row["image"] = os.path.relpath(img, spec["out"])
    if ours:
        row["gpu_bytes"] = int(mapper.GetGPUMemoryBytes())
        row["gpu_bytes_per_tet"] = float(mapper.GetGPUBytesPerTet())
        row["bytes_uploaded_first_frame"] = int(mapper.GetLastBytesUploaded())
        row["mapper_first_frame_ms"] = float(mapper.GetLastFrameMilliseconds())
        err = mapper.GetLastInputError()
        if err:
            row["input_error"] = err

    # Sort quality at the first camera.
    if sort is not None:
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
                grader = tv.vtkMPVONCVisibilitySort()
                s["order_violations"] = int(grader.CountOrderViolations(sort))
                s["graded_by"] = "vtkMPVONCVisibilitySort.CountOrderViolations(other)"
                mesh = grader.GetTetMesh()
            if mesh is not None:
                s["interior_faces"] = int((4 * mesh.GetNumberOfTets()
                                           - mesh.GetNumberOfBoundaryFaces()) // 2)
        except Exception as exc:  # noqa: BLE001 - recorded, not fatal
            s["error"] = "%s: %s" % (type(exc).__name__, exc)
        row["sort"] = s
        _tick(size)

    # The orbit.
    step = 360.0 / frames
    mapper_ms, uploads, passes, sort_internal = [], [], [], []
    for _ in range(frames):
        cam.Azimuth(step)
        t0 = time.perf_counter()
        win.Render()
        win.WaitForCompletion()
        row["frame_ms"].append(1000.0 * (time.perf_counter() - t0))
        _tick(size)
        if ours:
            mapper_ms.append(float(mapper.GetLastFrameMilliseconds()))
            uploads.append(int(mapper.GetLastBytesUploaded()))
            passes.append(int(mapper.GetLastPasses()))
        if sort is not None and sort.IsA("vtkMPVONCVisibilitySort"):
            sort_internal.append(1000.0 * sort.GetLastSortTime())
    row["frame_stats"] = summarize(row["frame_ms"])
    if ours:
        row["mapper_frame_ms"] = summarize(mapper_ms)
        row["bytes_uploaded_per_frame"] = summarize(uploads)
        row["passes"] = summarize(passes)
    if sort is not None and "error" not in row["sort"]:
        s = row["sort"]
        if sort_internal:
            s["sort_internal_ms"] = summarize(sort_internal)
        # Stand-alone sort timing at the orbit's camera positions (untimed frames).
        times = []
        try:
            for _ in range(min(frames, 4)):
                cam.Azimuth(step)
                ms, n = _drain_sort(sort)
                times.append(ms)
                s["ids_returned"] = n
            s["sort_ms"] = summarize(times)
        except Exception as exc:  # noqa: BLE001
            s["error"] = "%s: %s" % (type(exc).__name__, exc)

    # Untimed: statistics of the first camera (ours), then the accuracy image.
    set_camera(cam, data, cam_kind)
    if ours:
        mapper.CollectStatisticsOn()
        win.Render()
        win.WaitForCompletion()
        _tick(size)
        row["tets_visited_first_camera"] = int(mapper.GetLastTetsVisited())
        row["passes_first_camera"] = int(mapper.GetLastPasses())
        if hasattr(mapper, "GetLastPeelLimitReached"):
            row["peel_limit_reached"] = bool(mapper.GetLastPeelLimitReached())
        mapper.CollectStatisticsOff()
    ref = scene["ref_size"]
    if ref != size:
        win.SetSize(ref, ref)
        set_camera(cam, data, cam_kind)
        win.Render()
        win.WaitForCompletion()
        _tick(size)
        acc = os.path.join(spec["images"], "%s__%s__at%d.png" % (name, scene["id"], ref))
        _grab(win, acc)
        row["accuracy_image"] = os.path.relpath(acc, spec["out"])
    else:
        row["accuracy_image"] = row["image"]
    errors, warnings = msgs.take()
    row["vtk_errors"], row["vtk_warnings"] = errors, warnings
    row["status"] = "error" if (errors or row.get("input_error")) else "ok"
    if row["status"] == "error":
        row["reason"] = (row.get("input_error") or errors[0])[:300]
    return row


def _run_reference_scene(tv, data, prop, scene, spec):
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.vtkRenderingCore import vtkCamera
    cam = vtkCamera()
    set_camera(cam, data, scene["camera"])
    ref = tv.vtkTetVolumeReference()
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
    tv.vtkTetVolumeReference.CompositeOverBackground(ref.GetOutput(), [0.0, 0.0, 0.0], rgb)
    path = os.path.join(spec["images"], "reference__%s-%d-%s.png"
                        % (spec["dataset"], scene["size"], scene["camera"]))
    writer = vtkPNGWriter()
    writer.SetInputData(rgb)
    writer.SetFileName(path)
    writer.Write()
    return dict(status="ok", seconds=seconds, segments=int(ref.GetLastRenderSegments()),
                image=os.path.relpath(path, spec["out"]))


def _worker_main(spec_path):
    with open(spec_path) as f:
        spec = json.load(f)
    progress = open(spec["progress"], "a", buffering=1)

    def emit(**obj):
        progress.write(json.dumps(obj) + "\n")
        progress.flush()

    _TICK.append(lambda size: emit(event="tick", size=size))

    msgs = _Messages()
    tv = _import_vtk_rendering()
    kind = spec["kind"]
    if kind == "glinfo":
        win, ren = _make_window(64)
        win.Render()
        win.WaitForCompletion()
        caps = win.ReportCapabilities() or ""
        gl = parse_capabilities(caps)
        gl["window_class"] = win.GetClassName()
        gl["wait_for_completion"] = hasattr(win, "WaitForCompletion")
        classes = {m: True for m in MAPPERS}
        classes["cellproj"] = hasattr(tv, "vtkGPUCellProjectionMapper")
        emit(event="glinfo", gl=gl, available=classes)
        win.Finalize()
        return 0

    t0 = time.perf_counter()
    data = load_dataset(spec["data_dir"], spec["dataset"])
    prop = make_property(data, spec["dataset"])
    pd = data.GetPointData()
    emit(event="loaded", seconds=time.perf_counter() - t0, points=data.GetNumberOfPoints(),
         cells=data.GetNumberOfCells(), scalars=pd.GetScalars().GetName(),
         range=list(pd.GetScalars().GetRange()),
         nan_scalars=_count_nonfinite(pd.GetScalars()))
    if kind == "mapper" and spec.get("warmup") and spec["scenes"]:
        emit(event="warmup_start")
        try:
            emit(event="warmup", **_warmup(spec["mapper"], tv, data, prop))
        except Exception as exc:  # noqa: BLE001 - the scenes still run
            emit(event="warmup", error="%s: %s" % (type(exc).__name__, exc))
        msgs.take()
    for scene in spec["scenes"]:
        emit(event="start", scene=scene["id"])
        _check_fault(spec["mapper"], scene["id"])
        try:
            if kind == "reference":
                row = _run_reference_scene(tv, data, prop, scene, spec)
            else:
                row = _run_mapper_scene(spec["mapper"], tv, data, prop, scene, spec, msgs)
        except Exception as exc:  # noqa: BLE001 - a Python error is a row too
            import traceback
            row = dict(status="error", reason="%s: %s" % (type(exc).__name__, exc),
                       traceback=traceback.format_exc()[-2000:])
        try:
            import resource
            row["peak_rss_mib"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
        except ImportError:  # pragma: no cover
            pass
        emit(event="result", scene=scene["id"], row=row)
    return 0


def _count_nonfinite(array):
    try:
        import numpy as np
        from vtkmodules.util.numpy_support import vtk_to_numpy
        return int(np.count_nonzero(~np.isfinite(vtk_to_numpy(array))))
    except Exception:  # noqa: BLE001
        return None


# ---------------------------------------------------------------------------
# Parent side
# ---------------------------------------------------------------------------

class _Runner:
    def __init__(self, out, timeout, verbose=True, min_timeout=MIN_TIMEOUT):
        self.out = out
        self.work = os.path.join(out, "work")
        self.images = os.path.join(out, "images")
        os.makedirs(self.work, exist_ok=True)
        os.makedirs(self.images, exist_ok=True)
        self.timeout = timeout
        self.min_timeout = min_timeout
        self.verbose = verbose
        self.count = 0
        import threading
        self.lock = threading.Lock()
        pkg_parent = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
        self.env = dict(os.environ)
        self.env["PYTHONPATH"] = os.pathsep.join(
            [pkg_parent] + [p for p in self.env.get("PYTHONPATH", "").split(os.pathsep) if p])

    def log(self, *args):
        if self.verbose:
            with self.lock:
                print(*args, flush=True)

    def _limit(self, steps, size, adaptive=True):
        """Seconds the next step (frame) of a scene of size px may take, given the
        steps seen so far."""
        if not steps or not adaptive:
            return self.timeout
        expect = max(sec * (float(size) / fsize) ** 2 for sec, fsize in steps)
        return min(self.timeout, max(self.min_timeout, TIMEOUT_FACTOR * expect))

    def _launch(self, spec, tag):
        with self.lock:
            self.count += 1
            n = self.count
        base = os.path.join(self.work, "%03d-%s" % (n, tag))
        spec = dict(spec, progress=base + ".progress.jsonl", images=self.images, out=self.out)
        with open(base + ".spec.json", "w") as f:
            json.dump(spec, f, indent=1)
        open(spec["progress"], "w").close()
        logf = open(base + ".log", "w")
        proc = subprocess.Popen(
            [sys.executable, "-m", "tetvolume.bench", "--worker", base + ".spec.json"],
            stdout=logf, stderr=subprocess.STDOUT, env=self.env, start_new_session=True)
        logf.close()
        return proc, spec["progress"], base + ".log"

    def run(self, spec, tag):
        """Run a worker over spec["scenes"], relaunching after a crash or a
        timeout. Returns (events, results: scene id -> row)."""
        remaining = list(spec.get("scenes", []))
        sizes = {sc["id"]: sc["size"] for sc in remaining}
        results, events = OrderedDict(), []
        x_retries = 0
        steps = []  # (seconds, size) of the steps (frames) seen so far
        adaptive = spec.get("kind") == "mapper"  # references: --timeout per scene
        warmup = spec.get("kind") == "mapper"
        while True:
            proc, progress, log = self._launch(dict(spec, scenes=remaining, warmup=warmup), tag)
            current, started = None, time.monotonic()
            scene_t0 = started
            limit = self.timeout
            in_warmup = False
            offset, buf, timed_out = 0, "", False
            while True:
                rc = proc.poll()
                with open(progress) as f:
                    f.seek(offset)
                    chunk = f.read()
                    offset = f.tell()
                buf += chunk
                while "\n" in buf:
                    line, buf = buf.split("\n", 1)
                    if not line.strip():
                        continue
                    ev = json.loads(line)
                    now = time.monotonic()
                    if ev["event"] == "start":
                        current, started, scene_t0 = ev["scene"], now, now
                        limit = self._limit(steps, sizes.get(current, 1), adaptive)
                        in_warmup = False
                    elif ev["event"] == "tick":
                        steps.append((now - started, ev["size"]))
                        started = now
                        limit = self._limit(steps, sizes.get(current, 1), adaptive)
                    elif ev["event"] == "result":
                        results[ev["scene"]] = ev["row"]
                        ev["row"]["scene_seconds"] = now - scene_t0
                        steps.append((now - started, sizes.get(ev["scene"], 1)))
                        started = now
                        current = None
                        self.log("    %-26s %-16s %s" % (ev["scene"], spec.get("mapper", ""),
                                                         _short(ev["row"])))
                    else:
                        if ev["event"] == "warmup_start":
                            in_warmup = True
                        elif ev["event"] == "warmup":
                            in_warmup = False
                        events.append(ev)
                if rc is not None:
                    break
                if time.monotonic() - started > limit:
                    try:
                        os.killpg(proc.pid, signal.SIGKILL)
                    except OSError:
                        pass
                    proc.wait()
                    timed_out = True
                    rc = proc.returncode
                    break
                time.sleep(0.05)
            done = set(results)
            remaining = [s for s in remaining if s["id"] not in done]
            if not remaining:
                return events, results
            if in_warmup and current is None:
                # It died warming up on the small mesh: go on without the warm-up.
                self.log("    (%s died in its warm-up; going on without it)" % tag)
                events.append(dict(event="warmup_failed", log_tail=_tail(log)[-800:]))
                warmup = False
                continue
            # The worker ended before finishing: blame the scene it was on.
            if timed_out:
                status = "timeout"
                reason = "timeout: no progress for %.0f s" % limit
                if limit < self.timeout:
                    reason += (" (the limit: %g x the slowest frame so far of this mapper on "
                               "this dataset, scaled by pixel count, at least %g s)"
                               % (TIMEOUT_FACTOR, self.min_timeout))
            elif rc < 0:
                status = "crashed (%s)" % _signal_name(rc)
                reason = "the child process died of %s" % _signal_name(rc)
            elif rc != 0:
                status = "error"
                reason = "the child process exited with status %d" % rc
            else:
                status = "error"
                reason = "the child process exited without a result"
            tail = _tail(log)
            if not timed_out and any(x in tail for x in _X_FAILURES):
                # The X server went away (e.g. another xvfb-run on the same display
                # number): not the mapper's fault.  Try again, then say so.
                if x_retries < 2:
                    x_retries += 1
                    self.log("    (the X display failed; retrying)")
                    time.sleep(2.0)
                    continue
                status, reason = "error (X display)", ("the child lost its X display: "
                                                       "bad X server connection")
            if current is None:
                # Failed before any scene (import, data loading): all remaining fail.
                for s in remaining:
                    results[s["id"]] = dict(status=status, reason=reason + " (before the scene "
                                            "started)", log_tail=tail[-800:], log=_rel(log, self.out))
                    self.log("    %-26s %-16s %s" % (s["id"], spec.get("mapper", ""), status))
                return events, results
            results[current] = dict(status=status, reason=reason, log_tail=tail[-800:],
                                    log=_rel(log, self.out))
            self.log("    %-26s %-16s %s" % (current, spec.get("mapper", ""), status))
            remaining = [s for s in remaining if s["id"] != current]
            if not remaining:
                return events, results


_X_FAILURES = ("bad X server connection", "cannot open display", "Unable to open display",
               "Could not open display")


def _rel(path, out):
    return os.path.relpath(path, out)


def _short(row):
    if row.get("status") not in ("ok", "error") or "frame_stats" not in row:
        if "seconds" in row:
            return "%s  %.2f s" % (row.get("status"), row["seconds"])
        return "%s  %s" % (row.get("status"), row.get("reason", ""))
    st = row["frame_stats"]
    return "%s  first %.0f ms, median %s ms" % (
        row["status"], row["first_frame_ms"] or 0,
        "%.1f" % st["median"] if st["median"] is not None else "-")


def _skip_reason(mapper, dataset, size, no_skip):
    if no_skip:
        return None
    for rule in SKIP_RULES:
        if rule["mapper"] != mapper:
            continue
        if "min_size" in rule and size >= rule["min_size"]:
            return rule["reason"]
        if "min_tets" in rule and _KNOWN_TETS.get(dataset, 0) >= rule["min_tets"]:
            return rule["reason"]
    return None


def _parse_list(text, allowed, what):
    items = [x.strip() for x in text.split(",") if x.strip()]
    bad = [x for x in items if x not in allowed]
    if bad:
        raise TetVolumeError("unknown %s: %s (choose from %s)"
                             % (what, ", ".join(bad), ", ".join(allowed)))
    return items


def build_parser():
    p = argparse.ArgumentParser(
        prog="tetvolume bench",
        description="Benchmark the TetVolume mappers against VTK's unstructured-grid "
                    "mappers: frame times, GPU memory, sort quality and accuracy against "
                    "the exact CPU reference.")
    p.add_argument("--data", default=os.environ.get("TETVOLUME_DATA_DIR", "Data"),
                   help="the Data folder (default: $TETVOLUME_DATA_DIR or ./Data)")
    p.add_argument("--out", default=os.path.join("out", "bench"), help="output folder")
    p.add_argument("--quick", action="store_true",
                   help="CI-sized: post and tetraMesh only, 256x256, 3 orbit frames")
    p.add_argument("--datasets", help="comma-separated, from: " + ", ".join(DATASETS))
    p.add_argument("--sizes", help="comma-separated window sizes in pixels (square)")
    p.add_argument("--cameras", help="comma-separated, from: " + ", ".join(CAMERAS))
    p.add_argument("--mappers", help="comma-separated, from: " + ", ".join(MAPPERS))
    p.add_argument("--frames", type=int, help="orbit frames after the first (default 8, "
                   "quick 3)")
    p.add_argument("--timeout", type=float, help="seconds a child may go without progress "
                   "(a frame) before it is killed (default 420, quick 20; once the mapper drew "
                   "a frame of the dataset: at most %g x its slowest frame, scaled by pixel "
                   "count, at least %g s, quick 10 s)" % (TIMEOUT_FACTOR, MIN_TIMEOUT))
    p.add_argument("--reference-size", type=int, help="largest size the CPU reference is "
                   "rendered at (default 512, quick 256)")
    p.add_argument("--budget-minutes", type=float,
                   help="time budget of the run (default 25, quick: none; 0: none): a task "
                        "(a mapper on a dataset at one size) that would not finish within "
                        "it, judged from the same mapper and dataset at a smaller size, is "
                        "skipped and says so; sizes up to 512 run first")
    p.add_argument("--jobs", type=int, help="child processes at a time (default 1; quick 2); "
                   "more than 1 disturbs the timings")
    p.add_argument("--no-skip", action="store_true", help="also run the scenes SKIP_RULES "
                   "leaves out (slow CPU mappers on large meshes and windows)")
    p.add_argument("--no-plots", action="store_true", help="no PNG plots or contact sheet")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress output")
    p.add_argument("--report-only", action="store_true",
                   help="render nothing: rewrite BENCHMARKS.md and the plots from the "
                        "results.json already in --out")
    p.add_argument("--interleaved", action="store_true",
                   help="only frame times, every orbit position drawn by each mapper in "
                        "turn in one process and window, so that the ratios hold on a "
                        "machine whose load drifts (writes OUT/INTERLEAVED.md; the CPU "
                        "mappers are left out)")
    p.add_argument("--worker", help=argparse.SUPPRESS)
    return p


def _config(args):
    d = QUICK_DEFAULTS if args.quick else FULL_DEFAULTS
    cfg = dict(d)
    if args.datasets:
        cfg["datasets"] = _parse_list(args.datasets, list(DATASETS), "dataset")
    if args.sizes:
        try:
            cfg["sizes"] = [int(x) for x in args.sizes.split(",") if x.strip()]
        except ValueError:
            raise TetVolumeError("--sizes wants integers, e.g. 512,1024")
        if not cfg["sizes"] or min(cfg["sizes"]) < 8 or max(cfg["sizes"]) > 4096:
            raise TetVolumeError("--sizes: each size must be 8 to 4096 pixels")
    cfg["cameras"] = (_parse_list(args.cameras, list(CAMERAS), "camera") if args.cameras
                      else list(CAMERAS))
    cfg["mappers"] = (_parse_list(args.mappers, list(MAPPERS), "mapper") if args.mappers
                      else list(MAPPERS))
    if args.frames is not None:
        if args.frames < 1:
            raise TetVolumeError("--frames must be at least 1")
        cfg["frames"] = args.frames
    if args.timeout is not None:
        if args.timeout <= 0:
            raise TetVolumeError("--timeout must be positive")
        cfg["timeout"] = args.timeout
    if args.reference_size is not None:
        if args.reference_size < 8:
            raise TetVolumeError("--reference-size must be at least 8")
        cfg["reference_size"] = args.reference_size
    if args.budget_minutes is not None:
        if args.budget_minutes < 0:
            raise TetVolumeError("--budget-minutes must be 0 (none) or positive")
        cfg["budget_minutes"] = args.budget_minutes
    if args.jobs is not None:
        if args.jobs < 1:
            raise TetVolumeError("--jobs must be at least 1")
        cfg["jobs"] = args.jobs
    cfg["no_skip"] = bool(args.no_skip)
    cfg["quick"] = bool(args.quick)
    for name in cfg["datasets"]:
        for f in DATASETS[name]["files"]:
            if not os.path.isfile(os.path.join(args.data, f)):
                raise InputError("dataset %s: %s not found in the data folder %s"
                                 % (name, f, args.data))
    return cfg


def main(argv=None):
    """Entry point of ``tetvolume bench ARGS`` (argv without the program name)."""
    args = build_parser().parse_args(argv)
    if args.worker:
        return _worker_main(args.worker)
    if args.report_only:
        return _report_only(os.path.abspath(args.out), not args.no_plots)
    cfg = _config(args)
    if args.interleaved:
        from . import interleave
        return interleave.main(args, cfg, argv if argv is not None else sys.argv[1:])
    wall0 = time.time()
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)
    runner = _Runner(out, cfg["timeout"], verbose=not args.quiet,
                     min_timeout=min(cfg.get("min_timeout", MIN_TIMEOUT), cfg["timeout"]))
    data_dir = os.path.abspath(args.data)
    started = datetime.datetime.now().astimezone()
    results = OrderedDict(schema=SCHEMA_VERSION, generated=started.isoformat(timespec="seconds"),
                          command=["tetvolume", "bench"] + list(argv if argv is not None
                                                                else sys.argv[1:]),
                          settings=dict(cfg, data=data_dir, out=out),
                          machine=machine_info())
    results["method"] = dict(
        first_frame="wall clock of the first Render() of a fresh mapper until "
                    "WaitForCompletion() returned (glFinish): mesh preparation, sort, uploads "
                    "and the frame, in a GL context where another mapper of the same class "
                    "already drew this dataset once in a 64x64 window (so shader compilation "
                    "is not included, see cold start)",
        cold_start="the very first frame of the mapper class in the child's new GL context: "
                   "this dataset, oblique camera, 64x64 window, shader compilation (Mesa's "
                   "on-disk shader cache may be warm), GL set-up and mesh preparation",
        frame="wall clock of Render() + WaitForCompletion() per orbit frame (camera azimuth "
              "steps of 360/frames degrees around the focal point): sort, uploads, drawing",
        mapper_frame="ours only: the mapper's GetLastFrameMilliseconds() (CPU side of its "
                     "Render, not waiting for the GPU)",
        speedup_vs_vtk_pt="median frame time of vtk-pt divided by this mapper's, same scene "
                          "and run; >1 is faster than vtkProjectedTetrahedraMapper",
        sort_ms="InitTraversal() + draining GetNextCells(), outside the timed frames, at "
                "orbit camera positions; median",
        order_violations="interior faces ordered against their face plane, first camera",
        accuracy="PSNR / max / RMS error (RGB, 0..255) against vtkTetVolumeReference "
                 "(exact, double precision, composited over black) of the first camera, at "
                 "min(size, reference_size)",
        bytes="GPU bytes per tet and bytes uploaded per frame: ours only "
              "(GetGPUBytesPerTet, GetLastBytesUploaded); null = n/a (VTK's mappers are not "
              "instrumented)",
        transfer_function="TetVolumeTestUtilities.cxx MakeProperty: colour map of 5 nodes, 3 "
                          "opacity peaks whose interior nodes are not colour nodes, unit "
                          "distance = diagonal / 10; opacity convention 0 (a / unit)")

    runner.log("tetvolume bench: %s -> %s" % (", ".join(cfg["datasets"]), out))
    # GL strings and which classes this build has.
    events, _ = runner.run(dict(kind="glinfo", scenes=[]), "glinfo")
    gl = next((e for e in events if e.get("event") == "glinfo"), None)
    if gl is None:
        results["gl"] = dict(error="could not open a GL window: see %s" % runner.work)
        available = {m: m != "cellproj" for m in MAPPERS}
        runner.log("  no GL window could be opened; every mapper row will fail")
    else:
        results["gl"] = gl["gl"]
        available = gl["available"]
        runner.log("  GL: %s | %s | %s" % (gl["gl"].get("vendor"), gl["gl"].get("renderer"),
                                           gl["gl"].get("version")))
    results["mappers"] = OrderedDict(
        (m, dict(MAPPERS[m], available=bool(available.get(m)))) for m in cfg["mappers"])
    results["cameras"] = OrderedDict((c, CAMERAS[c]) for c in cfg["cameras"])
    results["datasets"] = OrderedDict()
    results["references"] = []

    # Tasks: the reference of each dataset, and each (dataset, mapper, size),
    # each in its own child process(es).  Run in this order: references and
    # the GPU-side mappers at the small sizes, then the CPU mappers there,
    # then the large sizes from the smallest mesh up, so that a time budget
    # cuts the most expensive scenes, not the headline ones.
    small = [z for z in cfg["sizes"] if z <= BUDGET_SMALL_SIZE]
    large = [z for z in cfg["sizes"] if z > BUDGET_SMALL_SIZE]
    by_tets = sorted(cfg["datasets"], key=lambda d: _KNOWN_TETS.get(d, 0))
    tasks, pre_rows = [], {}
    for phase, (dsets, sizes, which) in enumerate([
            (cfg["datasets"], small, lambda m: m not in CPU_MAPPERS),
            (by_tets, small, lambda m: m in CPU_MAPPERS),
            (by_tets, large, lambda m: True)]):
        for ds in dsets:
            if phase == 0:
                ref_sizes = sorted({min(z, cfg["reference_size"]) for z in cfg["sizes"]})
                tasks.append(dict(key=(ds, "reference", 0), spec=dict(
                    kind="reference", mapper="reference", dataset=ds, data_dir=data_dir,
                    scenes=[dict(id="%s-%d-%s" % (ds, r, c), size=r, camera=c)
                            for r in ref_sizes for c in cfg["cameras"]])))
            for size in sizes:
                for m in (m for m in cfg["mappers"] if which(m)):
                    scenes = []
                    for c in cfg["cameras"]:
                        sid = scene_id(ds, size, c)
                        base = dict(mapper=m, dataset=ds, size=size, camera=c, scene=sid)
                        if not available.get(m):
                            pre_rows[(m, sid)] = dict(base, status="unavailable",
                                                      reason="this build has no %s" % (
                                                          MAPPERS[m]["classes"].split(" ")[0]))
                            continue
                        why = _skip_reason(m, ds, size, cfg["no_skip"])
                        if why:
                            pre_rows[(m, sid)] = dict(base, status="skipped", reason=why)
                            continue
                        scenes.append(dict(id=sid, size=size, camera=c,
                                           ref_size=min(size, cfg["reference_size"])))
                    if scenes:
                        tasks.append(dict(key=(ds, m, size), spec=dict(
                            kind="mapper", mapper=m, dataset=ds, data_dir=data_dir,
                            frames=cfg["frames"], scenes=scenes)))
    done, walls = {}, {}
    budget = cfg.get("budget_minutes")
    t_start = time.monotonic()

    def estimate(key):
        """Seconds a (dataset, mapper, size) task should take, from a finished
        task of the same mapper and dataset (scaled by pixel count), or None."""
        ds, m, size = key
        est = None
        for k, w in walls.items():
            if k[0] != ds or k[1] != m or not k[2]:
                continue
            scenes = sum(r.get("scene_seconds", 0.0) for r in done[k][1].values())
            # Start-up and warm-up as they were; the scenes scaled by pixel count
            # (an upper bound for the geometry-bound mappers).
            e = max(0.0, w - scenes) + scenes * (float(size) / k[2]) ** 2
            est = e if est is None else max(est, e)
        return est

    def run_task(task):
        key, spec = task["key"], task["spec"]
        if budget and key[1] != "reference":
            est = estimate(key)
            left = budget * 60.0 - (time.monotonic() - t_start)
            if left <= 0 or (est is not None and est > left):
                est = est or 0.0
                why = ("skipped (time budget): about %.0f s expected (from the %s task of this "
                       "mapper and dataset, scaled by pixel count), %.0f s of the %g-minute "
                       "budget left; --budget-minutes 0 runs everything"
                       % (est, "/".join("%dpx" % k[2] for k in walls
                                       if k[0] == key[0] and k[1] == key[1] and k[2]),
                          max(0.0, left), budget))
                done[key] = ([], {sc["id"]: dict(status="skipped", reason=why)
                                  for sc in spec["scenes"]})
                runner.log("%s / %s / %s: skipped (time budget: %.0f s expected, %.0f s left)"
                           % (key[0], key[1], key[2] or "-", est, max(0.0, left)))
                return
        runner.log("%s / %s%s: %d scene(s)" % (key[0], key[1],
                                               " / %d px" % key[2] if key[2] else "",
                                               len(spec["scenes"])))
        t0 = time.monotonic()
        tag = "%s-%s" % (key[0], key[1]) + ("-%d" % key[2] if key[2] else "")
        done[key] = runner.run(spec, tag)
        walls[key] = time.monotonic() - t0

    if cfg["jobs"] > 1:
        from concurrent.futures import ThreadPoolExecutor
        with ThreadPoolExecutor(max_workers=cfg["jobs"]) as pool:
            list(pool.map(run_task, tasks))
    else:
        for t in tasks:
            run_task(t)

    rows = []
    for ds in cfg["datasets"]:
        events, refs = done.get((ds, "reference", 0), ([], {}))
        loaded = next((e for e in events if e.get("event") == "loaded"), None)
        results["datasets"][ds] = dict(DATASETS[ds], transfer_function=TRANSFER_FUNCTIONS[ds])
        if loaded:
            results["datasets"][ds].update(points=loaded["points"], tets=loaded["cells"],
                                           scalar_name=loaded["scalars"],
                                           scalar_range=loaded["range"],
                                           nonfinite_scalars=loaded["nan_scalars"],
                                           load_seconds=loaded["seconds"])
        for task in tasks:
            if task["key"] == (ds, "reference", 0):
                for sc in task["spec"]["scenes"]:
                    results["references"].append(dict(
                        refs.get(sc["id"], dict(status="error", reason="no result")),
                        dataset=ds, camera=sc["camera"], size=sc["size"]))
        for m in cfg["mappers"]:
            for size in cfg["sizes"]:
                events, got = done.get((ds, m, size), ([], {}))
                cold = next((e for e in events if e.get("event") == "warmup"
                             and e.get("ms") is not None), None)
                for c in cfg["cameras"]:
                    sid = scene_id(ds, size, c)
                    if (m, sid) in pre_rows:
                        rows.append(pre_rows[(m, sid)])
                        continue
                    row = dict(mapper=m, dataset=ds, size=size, camera=c, scene=sid)
                    row.update(got.get(sid, dict(status="error", reason="no result")))
                    if cold and row["status"] not in ("skipped",):
                        row["cold_start_ms"] = cold["ms"]
                    rows.append(row)
    results["task_seconds"] = ["%s %s %s: %.1f" % (k[0], k[1], k[2] or "", w)
                               for k, w in walls.items()]

    _add_accuracy(rows, results["references"], out)
    _add_ratios(rows)
    results["rows"] = rows
    results["summary"] = _summary(rows, cfg)
    results["wall_seconds"] = time.time() - wall0
    plots = {}
    if not args.no_plots:
        try:
            plots = write_plots(results, out)
        except Exception as exc:  # noqa: BLE001 - tables and JSON still come out
            plots = dict(error="%s: %s" % (type(exc).__name__, exc))
            runner.log("  plots failed: %s" % plots["error"])
    results["plots"] = plots
    results["wall_seconds"] = time.time() - wall0
    with open(os.path.join(out, "results.json"), "w") as f:
        json.dump(results, f, indent=1)
    with open(os.path.join(out, "BENCHMARKS.md"), "w") as f:
        f.write(markdown_report(results))
    n_ok = sum(1 for r in rows if r["status"] == "ok")
    runner.log("done in %.0f s: %d of %d rows ok; %s" % (
        results["wall_seconds"], n_ok, len(rows), os.path.join(out, "BENCHMARKS.md")))
    return 0 if n_ok > 0 else 1


def _report_only(out, plots):
    path = os.path.join(out, "results.json")
    if not os.path.isfile(path):
        raise InputError("no %s to report on" % path)
    with open(path) as f:
        results = json.load(f, object_pairs_hook=OrderedDict)
    results["summary"] = _summary(results["rows"], results["settings"])
    if plots:
        results["plots"] = write_plots(results, out)
        with open(path, "w") as f:
            json.dump(results, f, indent=1)
    with open(os.path.join(out, "BENCHMARKS.md"), "w") as f:
        f.write(markdown_report(results))
    print("rewrote %s" % os.path.join(out, "BENCHMARKS.md"))
    return 0


def _add_accuracy(rows, references, out):
    refs = {(r["dataset"], r["camera"], r["size"]): r for r in references}
    for row in rows:
        if "accuracy_image" not in row:
            continue
        size = None
        try:
            img = read_png(os.path.join(out, row["accuracy_image"]))
            size = img.shape[1]
            ref = refs.get((row["dataset"], row["camera"], size))
            if ref is None or ref.get("status") != "ok":
                row["accuracy"] = dict(error="no reference image at %d" % size)
                continue
            acc = compare_rgb(img, read_png(os.path.join(out, ref["image"])))
            acc.update(compared_at=size, reference_image=ref["image"],
                       image=row["accuracy_image"])
            row["accuracy"] = acc
        except Exception as exc:  # noqa: BLE001
            row["accuracy"] = dict(error="%s: %s" % (type(exc).__name__, exc), compared_at=size)


def _median_of(row):
    st = row.get("frame_stats") or {}
    return st.get("median")


def _add_ratios(rows):
    base = {r["scene"]: _median_of(r) for r in rows
            if r["mapper"] == BASELINE_MAPPER and r["status"] == "ok"}
    for row in rows:
        b, t = base.get(row["scene"]), _median_of(row)
        row["speedup_vs_vtk_pt"] = (b / t) if (b and t and row["status"] == "ok") else None


def _summary(rows, cfg):
    s = OrderedDict()
    s["rows"] = len(rows)
    s["status_counts"] = OrderedDict()
    for r in rows:
        s["status_counts"][r["status"]] = s["status_counts"].get(r["status"], 0) + 1
    s["failures"] = [dict(mapper=r["mapper"], scene=r["scene"], status=r["status"],
                          reason=r.get("reason", "")) for r in rows
                     if r["status"] not in ("ok", "skipped", "unavailable")]
    per = OrderedDict()
    for m in cfg["mappers"]:
        mine = [r for r in rows if r["mapper"] == m and r["status"] == "ok"]
        ps = [r["accuracy"]["psnr"] for r in mine if "psnr" in r.get("accuracy", {})]
        sp = [r["speedup_vs_vtk_pt"] for r in mine if r.get("speedup_vs_vtk_pt")]
        bpt = [r["gpu_bytes_per_tet"] for r in mine if r.get("gpu_bytes_per_tet")]
        by_size = OrderedDict(
            (str(z), summarize([r["accuracy"]["psnr"] for r in mine if r["size"] == z
                                and "psnr" in r.get("accuracy", {})])) for z in cfg["sizes"])
        per[m] = dict(ok_rows=len(mine), psnr=summarize(ps), psnr_by_size=by_size,
                      speedup_vs_vtk_pt=summarize(sp), gpu_bytes_per_tet=summarize(bpt))
    s["per_mapper"] = per
    # Headline: LOX post at 512x512 (or the first dataset and size of the run).
    ds = "lox" if "lox" in cfg["datasets"] else cfg["datasets"][0]
    size = 512 if 512 in cfg["sizes"] else cfg["sizes"][0]
    head = []
    for r in rows:
        if r["dataset"] == ds and r["size"] == size:
            head.append(dict(mapper=r["mapper"], camera=r["camera"], status=r["status"],
                             frame_ms_median=_median_of(r),
                             speedup_vs_vtk_pt=r.get("speedup_vs_vtk_pt"),
                             psnr=(r.get("accuracy") or {}).get("psnr")))
    s["headline"] = dict(dataset=ds, size=size, rows=head)
    return s


# ---------------------------------------------------------------------------
# Report
# ---------------------------------------------------------------------------

def _fmt(v, spec="%.1f", none="n/a"):
    if v is None:
        return none
    try:
        return spec % v
    except TypeError:
        return str(v)


def _frame_cell(row):
    st = row.get("frame_stats") or {}
    if st.get("median") is None:
        return "-"
    return "%s [%s-%s]" % (_fmt(st["median"]), _fmt(st["min"]), _fmt(st["max"]))


def _sort_cells(row):
    s = row.get("sort")
    if not s:
        return "-", "-"
    if "error" in s and "sort_ms" not in s:
        return "error", "error"
    ms = (s.get("sort_ms") or {}).get("median")
    v = s.get("order_violations")
    vtxt = "-" if v is None else ("%d" % v + (" / %d" % s["interior_faces"]
                                             if s.get("interior_faces") else ""))
    return _fmt(ms, "%.3g"), vtxt


def table_rows(results, dataset):
    """Markdown rows of one dataset's table."""
    lines = []
    for r in results["rows"]:
        if r["dataset"] != dataset:
            continue
        acc = r.get("accuracy") or {}
        sort_ms, viol = _sort_cells(r)
        up = (r.get("bytes_uploaded_per_frame") or {}).get("median")
        status = r["status"]
        if status not in ("ok",):
            status = "**%s**" % status if status not in ("skipped", "unavailable") else status
        psnr = _fmt(acc.get("psnr")) if "psnr" in acc else "-"
        if "psnr" in acc and acc.get("compared_at") != r["size"]:
            psnr += " @%d" % acc["compared_at"]
        lines.append("| %d | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["size"], r["camera"], r["mapper"], status,
            _fmt(r.get("first_frame_ms"), "%.0f", "-"), _frame_cell(r),
            _fmt(r.get("speedup_vs_vtk_pt"), "%.2f", "-"), psnr,
            _fmt(acc.get("max_error"), "%.0f", "-"),
            _fmt(r.get("gpu_bytes_per_tet"), "%.1f") if r["status"] == "ok" else "-",
            (_fmt(up, "%.0f") if r["status"] == "ok" else "-"), sort_ms + " | " + viol))
    return lines


TABLE_HEADER = ("| size | camera | mapper | status | first frame ms | frame ms median [min-max] "
                "| x VTK PT speed | PSNR dB | max err | GPU B/tet | upload B/frame | sort ms "
                "| order violations / interior faces |\n"
                "|---:|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")


def markdown_report(results):
    m = results["machine"]
    gl = results.get("gl", {})
    st = results["settings"]
    L = ["# TetVolume benchmark", ""]
    L.append("Generated %s by `%s` in %.0f s." % (results["generated"],
                                                 " ".join(results["command"]),
                                                 results.get("wall_seconds", 0)))
    L.append("")
    L.append("- Machine: %s, %s cores, %s GiB, %s (load average at start %s)" % (
        m.get("cpu_model"), m.get("cores"), m.get("memory_gib", "?"), m.get("platform"),
        ", ".join("%.2f" % x for x in m.get("load_average_at_start", []))))
    L.append("- OpenGL: vendor `%s`, renderer `%s`, version `%s`" % (
        gl.get("vendor", "?"), gl.get("renderer", "?"), gl.get("version", "?")))
    L.append("- VTK %s, Python %s, numpy %s" % (m.get("vtk"), m.get("python"), m.get("numpy")))
    L.append("- Sizes %s, cameras %s, %d orbit frames after the first, reference at up to "
             "%d px, %.0f s timeout per scene%s" % (
                 ", ".join("%dx%d" % (s, s) for s in st["sizes"]), ", ".join(st["cameras"]),
                 st["frames"], st["reference_size"], st["timeout"],
                 ", quick mode" if st.get("quick") else ""))
    if st.get("budget_minutes"):
        L.append("- Time budget %g minutes: sizes up to %d px run first (GPU-side mappers, "
                 "then the CPU ones), larger sizes after, smallest mesh first"
                 % (st["budget_minutes"], BUDGET_SMALL_SIZE))
    if st.get("jobs", 1) > 1:
        L.append("- **%d child processes ran at a time: the timings disturb each other** "
                 "(this run checks completeness, it is no measurement)" % st["jobs"])
    L.append("")
    L.append("## What the figures include")
    L.append("")
    for k, v in results["method"].items():
        L.append("- **%s**: %s." % (k.replace("_", " "), v))
    L.append("- **PSNR `@N`**: compared on an extra NxN render of the same camera by the "
             "same mapper, since the reference was rendered at NxN.")
    skipped = sorted({r["reason"] for r in results["rows"] if r["status"] == "skipped"
                      and not r["reason"].startswith("skipped (time budget)")})
    L.append("- Skipped scenes (SKIP_RULES in bench.py; `--no-skip` runs them): %s."
             % ("; ".join(skipped) if skipped else "none"))
    cut = OrderedDict()
    for r in results["rows"]:
        if r["status"] == "skipped" and r["reason"].startswith("skipped (time budget)"):
            cut.setdefault("%s on %s at %d px" % (r["mapper"], r["dataset"], r["size"]), 0)
            cut["%s on %s at %d px" % (r["mapper"], r["dataset"], r["size"])] += 1
    if cut:
        L.append("- **Cut by the %g-minute time budget** (`--budget-minutes`; each would have "
                 "taken longer than the time left, judged from the same mapper and dataset at "
                 "a smaller size; the rows give the estimates): %s." % (
                     st.get("budget_minutes"), "; ".join(cut)))
    L.append("")
    L.append("## Headline")
    L.append("")
    L.extend(headline_lines(results))
    L.append("")
    L.append("## Mappers")
    L.append("")
    for k, v in results["mappers"].items():
        L.append("- `%s`: %s%s" % (k, v["classes"], "" if v["available"] else
                                   " (not in this build)"))
    L.append("")
    for ds, info in results["datasets"].items():
        L.append("## %s" % info["title"])
        L.append("")
        L.append("%s points, %s tets, scalars %s, range %s." % (
            info.get("points", "?"), info.get("tets", "?"), info.get("scalar_name", "?"),
            ", ".join("%.4g" % x for x in info.get("scalar_range", []))))
        refs = [r for r in results["references"] if r["dataset"] == ds]
        L.append("Reference render time: %s." % ", ".join(
            "%s %d px %s" % (r["camera"], r["size"],
                             ("%.1f s" % r["seconds"]) if r.get("status") == "ok"
                             else r.get("status")) for r in refs))
        colds = []
        for mk in results["mappers"]:
            r = next((x for x in results["rows"] if x["dataset"] == ds and x["mapper"] == mk
                      and x.get("cold_start_ms") is not None), None)
            if r is not None:
                colds.append("%s %.0f ms" % (mk, r["cold_start_ms"]))
        if colds:
            L.append("Cold start (first frame of the mapper class in a new GL context, 64x64): "
                     "%s." % ", ".join(colds))
        L.append("")
        L.append(TABLE_HEADER)
        L.extend(table_rows(results, ds))
        L.append("")
    fails = results["summary"]["failures"]
    L.append("## Failures")
    L.append("")
    if not fails:
        L.append("None.")
    for f in fails:
        L.append("- `%s` on %s: %s (%s)" % (f["mapper"], f["scene"], f["status"], f["reason"]))
    L.append("")
    plots = results.get("plots") or {}
    if plots and "error" not in plots:
        L.append("## Plots")
        L.append("")
        for name, path in plots.items():
            L.append("- %s: `%s`" % (name, path))
        L.append("")
    return "\n".join(L) + "\n"


def headline_lines(results):
    s = results["summary"]
    h = s["headline"]
    L = []
    title = results["datasets"].get(h["dataset"], {}).get("title", h["dataset"])
    L.append("%s at %dx%d, median frame time (ms) and speed relative to "
             "vtkProjectedTetrahedraMapper with its default sort (x VTK PT, >1 = faster):"
             % (title, h["size"], h["size"]))
    L.append("")
    cams = list(results["cameras"])
    L.append("| mapper | " + " | ".join(cams) + " |")
    L.append("|---|" + "---:|" * len(cams))
    for m in results["mappers"]:
        cells = []
        for c in cams:
            r = next((x for x in h["rows"] if x["mapper"] == m and x["camera"] == c), None)
            if r is None:
                cells.append("-")
            elif r["status"] != "ok":
                cells.append(r["status"])
            else:
                cells.append("%s ms (x%s)" % (_fmt(r["frame_ms_median"]),
                                             _fmt(r["speedup_vs_vtk_pt"], "%.2f", "-")))
        L.append("| %s | %s |" % (m, " | ".join(cells)))
    L.append("")
    sizes = [str(z) for z in results["settings"]["sizes"]]
    L.append("PSNR against the exact reference over the successful scenes of each size "
             "(median [min-max] dB, n scenes), GPU bytes per tet (median [min-max] over all "
             "datasets):")
    L.append("")
    L.append("| mapper | ok rows | " + " | ".join("PSNR %s px" % z for z in sizes)
             + " | GPU B/tet |")
    L.append("|---|---:|" + "---:|" * len(sizes) + "---:|")

    def cell(ps):
        if not ps or not ps["n"]:
            return "-"
        return "%s [%s-%s], n=%d" % (_fmt(ps["median"]), _fmt(ps["min"]), _fmt(ps["max"]),
                                     ps["n"])
    for m, p in s["per_mapper"].items():
        b = p["gpu_bytes_per_tet"]
        by = p.get("psnr_by_size") or {}
        L.append("| %s | %d | %s | %s |" % (
            m, p["ok_rows"], " | ".join(cell(by.get(z)) for z in sizes),
            "%s [%s-%s]" % (_fmt(b["median"]), _fmt(b["min"]), _fmt(b["max"]))
            if b["n"] else "n/a"))
    return L


# ---------------------------------------------------------------------------
# Plots
# ---------------------------------------------------------------------------

def write_plots(results, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    rows = results["rows"]
    mappers = [m for m, v in results["mappers"].items() if v["available"]]
    sizes = results["settings"]["sizes"]
    datasets = list(results["datasets"])
    cams = list(results["cameras"])
    groups = [(d, c) for d in datasets for c in cams]
    by = {(r["mapper"], r["dataset"], r["size"], r["camera"]): r for r in rows}
    colors = plt.get_cmap("tab10")
    paths = OrderedDict()

    def grouped(metric, ylabel, fname, title, log):
        fig, axes = plt.subplots(len(sizes), 1, figsize=(max(8, 1.1 * len(groups) + 2),
                                                         3.6 * len(sizes)), squeeze=False)
        width = 0.8 / max(1, len(mappers))
        for ax, size in zip(axes[:, 0], sizes):
            x = np.arange(len(groups))
            for i, m in enumerate(mappers):
                vals, lo, hi = [], [], []
                for g, (d, c) in enumerate(groups):
                    r = by.get((m, d, size, c))
                    v = metric(r) if r is not None and r["status"] == "ok" else None
                    vals.append(v[0] if v else np.nan)
                    lo.append(v[1] if v else np.nan)
                    hi.append(v[2] if v else np.nan)
                    if r is not None and r["status"] not in ("ok", "skipped", "unavailable"):
                        ax.text(x[g] + (i - len(mappers) / 2 + 0.5) * width, 0.02, "X",
                                transform=ax.get_xaxis_transform(), ha="center",
                                color=colors(i), fontsize=8, fontweight="bold")
                vals, lo, hi = map(np.array, (vals, lo, hi))
                err = np.vstack([vals - lo, hi - vals])
                ax.bar(x + (i - len(mappers) / 2 + 0.5) * width, vals, width,
                       yerr=None if np.all(np.isnan(err)) else err, capsize=1.5,
                       label=m, color=colors(i))
            ax.set_xticks(x)
            ax.set_xticklabels(["%s\n%s" % (d, c) for d, c in groups], fontsize=7)
            if log and any(p.get_height() > 0 for p in ax.patches
                           if np.isfinite(p.get_height())):
                ax.set_yscale("log")
            ax.set_ylabel(ylabel)
            ax.set_title("%s, %dx%d" % (title, size, size), fontsize=10)
            ax.grid(axis="y", alpha=0.3)
        handles, labels = axes[0, 0].get_legend_handles_labels()
        fig.legend(handles, labels, fontsize=7, ncol=min(6, len(mappers)), loc="upper center",
                   bbox_to_anchor=(0.5, 1.0), frameon=False)
        fig.tight_layout(rect=(0, 0, 1, 1 - 0.3 / (3.6 * len(sizes))))
        path = os.path.join(out, fname)
        fig.savefig(path, dpi=90)
        plt.close(fig)
        return os.path.relpath(path, out)

    def frame_metric(r):
        st = r.get("frame_stats") or {}
        if st.get("median") is None:
            return None
        return st["median"], st["min"], st["max"]

    def psnr_metric(r):
        a = r.get("accuracy") or {}
        return (a["psnr"], a["psnr"], a["psnr"]) if "psnr" in a else None

    paths["frame_times"] = grouped(
        frame_metric, "ms per frame (log)", "frame_times.png",
        "Median orbit frame time (bars: min-max; Render + WaitForCompletion; X = failed)", True)
    paths["psnr"] = grouped(psnr_metric, "PSNR dB vs exact reference", "psnr.png",
                            "PSNR against vtkTetVolumeReference (X = failed)", False)
    paths["contact_sheet"] = contact_sheet(results, out, mappers)
    return paths


def contact_sheet(results, out, mappers):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = results["rows"]
    refs = {(r["dataset"], r["camera"], r["size"]): r for r in results["references"]}
    by = {(r["mapper"], r["scene"]): r for r in rows}
    scenes = []
    for r in rows:
        key = (r["dataset"], r["size"], r["camera"], r["scene"])
        if key not in scenes:
            scenes.append(key)
    import numpy as np
    cols = ["reference"] + mappers
    tile = 1.45
    fig_h = tile * len(scenes) + 0.5
    fig, axes = plt.subplots(len(scenes), len(cols), figsize=(tile * len(cols), fig_h),
                             squeeze=False)
    for i, (ds, size, cam, sid) in enumerate(scenes):
        ref_size = min(size, results["settings"]["reference_size"])
        for j, col in enumerate(cols):
            ax = axes[i, j]
            ax.set_xticks([])
            ax.set_yticks([])
            label, img = "", None
            if col == "reference":
                ref = refs.get((ds, cam, ref_size))
                if ref and ref.get("status") == "ok":
                    img = os.path.join(out, ref["image"])
                    label = "%d px" % ref_size
                else:
                    label = ref.get("status", "missing") if ref else "missing"
            else:
                r = by.get((col, sid))
                if r is not None and r.get("accuracy_image"):
                    img = os.path.join(out, r["accuracy_image"])
                    a = r.get("accuracy") or {}
                    label = ("%.1f dB" % a["psnr"]) if "psnr" in a else r["status"]
                    if r["status"] != "ok":
                        label = r["status"] + " " + label
                elif r is not None:
                    label = r["status"]
            if img and os.path.exists(img):
                ax.imshow(read_png(img))
            else:
                ax.imshow(np.full((8, 8, 3), 0.47))
                ax.text(0.5, 0.5, "\n".join(_wrap(label, 14)), ha="center", va="center",
                        fontsize=6, color="white", transform=ax.transAxes)
                label = ""
            ax.set_xlabel(label, fontsize=6, labelpad=1)
            if i == 0:
                ax.set_title(col, fontsize=7)
            if j == 0:
                ax.set_ylabel("%s\n%d %s" % (ds, size, cam), fontsize=6)
    fig.suptitle("First-camera images (at the reference size) and PSNR vs the exact "
                 "reference", fontsize=8, y=1 - 0.1 / fig_h)
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.3 / fig_h), pad=0.2, h_pad=0.3, w_pad=0.1)
    path = os.path.join(out, "contact_sheet.png")
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return os.path.relpath(path, out)


def _wrap(text, n):
    words, lines, cur = str(text).split(), [], ""
    for w in words:
        if cur and len(cur) + 1 + len(w) > n:
            lines.append(cur)
            cur = w
        else:
            cur = (cur + " " + w).strip()
    if cur:
        lines.append(cur)
    return lines[:4]


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except TetVolumeError as exc:
        print("tetvolume bench: %s" % exc, file=sys.stderr)
        sys.exit(1)
