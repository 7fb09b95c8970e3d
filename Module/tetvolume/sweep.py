"""The random camera sweep: both TetVolume mappers against the exact reference.

Each scene is drawn from ``numpy.random.default_rng([seed, index])`` alone,
so ``tetvolume sweep --seed S --scene I`` renders scene I of seed S again,
whatever else was swept.  A scene is one mesh, one camera, perspective or
parallel, composite or maximum intensity, point or cell scalars and a small
window (64 to 96 px, odd or even), rendered by ``vtkGPUTetraRayCastMapper``
and ``vtkGPUCellProjectionMapper`` and compared over black, channel by
channel, with ``vtkTetVolumeReference`` (exact, double precision, along the
mappers' own float rays: ``MatchMapperRounding``, so that a ray within float
rounding of a plane of faces falls on the side theirs does; ``--exact-rays``
for the exact pixel rays).

Camera kinds (scene I has kind ``KINDS[I % 6]``):

- ``random``: any direction, 1.3 to 4 radii from a point near the centre;
- ``inside``: the eye at a random point of a random tet;
- ``boundary``: the eye on a random boundary face, exactly as computed in
  double precision (so on the face to rounding) or moved off it by 1e-9 to
  1e-6 of the mesh's size;
- ``vertex``: the eye on a mesh vertex (half of them on the boundary);
- ``edge``: the eye at the midpoint of a tet edge;
- ``axis``: looking along a grid axis at the bounds' centre (the "reset the
  camera to an axis" view of many applications) or at a mesh vertex with
  an odd window, so a pixel row's rays lie in a layer of faces.

A scene fails a mapper's bound (the issues': ray caster 50 dB and 16/255,
cell projection 45 dB and 32/255) if its PSNR is lower or a pixel is
further off.  The reference's cost grows with the pixels each tet covers,
so scenes with the eye inside LOX post or Blunt Fin take a few seconds.
"""

import sys
import time

import numpy as np

from . import vtkRenderingTetVolume as _wrapped
from .errors import InputError

KINDS = ("random", "inside", "boundary", "vertex", "edge", "axis")
METHODS = ("raycast", "projection")
# The issues' bounds: (minimum PSNR in dB, largest error of one channel, 0..255).
BOUNDS = {"raycast": (50.0, 16.0), "projection": (45.0, 32.0)}

# name: (files relative to the data folder, PLOT3D function or None)
MESHES = {
    "lox": (("lox-post/postxyz.bin", "lox-post/postq.bin"), 153),
    "bluntfin": (("blunt-fin/bluntfinxyz.bin", "blunt-fin/bluntfinq.bin"), 153),
    "spx": (("spx/spx.vtk",), None),
    "post": (("small/post.vtk",), None),
    "tetra": (("small/tetraMesh.vtk",), None),
    "torus": (("generated/torus.vtu",), None),
}
SMALL_MESHES = ("spx", "post", "tetra", "torus")


# ---------------------------------------------------------------------------
# meshes


class Mesh:
    """One dataset split into tets, with what the cameras are drawn from."""

    def __init__(self, name, data_dir):
        from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
        from vtkmodules.vtkFiltersCore import vtkPointDataToCellData

        from . import readers, render

        files, function = MESHES[name]
        paths = [f"{data_dir}/{f}" for f in files]
        data = readers.read_dataset(*paths, function=function or 153)
        data = render.split_to_tets(data)
        assoc, scalars = readers.select_scalars(data, None, paths[0])
        if assoc != "point":
            raise InputError(f"{paths[0]}: the sweep needs point scalars")
        data, scalars = render.with_scalar_magnitude(data, assoc, scalars)
        # Cell scalars: each tet's mean of its corners, as a second array.
        to_cells = vtkPointDataToCellData()
        to_cells.SetInputData(data)
        to_cells.PassPointDataOn()
        to_cells.Update()
        cell = vtk_to_numpy(to_cells.GetOutput().GetCellData().GetArray(scalars))
        cell_array = numpy_to_vtk(np.asarray(cell, dtype=np.float64), deep=True)
        cell_array.SetName("sweep_cell_scalars")
        data.GetCellData().AddArray(cell_array)
        self.name = name
        self.data = data
        self.point_scalars = scalars
        self.cell_scalars = "sweep_cell_scalars"
        self.points = vtk_to_numpy(data.GetPoints().GetData()).astype(np.float64)
        cells = vtk_to_numpy(data.GetCells().GetConnectivityArray()).astype(np.int64)
        self.tets = cells.reshape(-1, 4)
        faces = np.sort(np.concatenate([self.tets[:, [1, 2, 3]], self.tets[:, [0, 2, 3]],
                                        self.tets[:, [0, 1, 3]], self.tets[:, [0, 1, 2]]]), axis=1)
        unique, counts = np.unique(faces, axis=0, return_counts=True)
        self.boundary_faces = unique[counts == 1]
        b = np.array(data.GetBounds(), dtype=np.float64)
        self.lo, self.hi = b[0::2], b[1::2]
        self.center = 0.5 * (self.lo + self.hi)
        self.radius = 0.5 * float(np.linalg.norm(self.hi - self.lo))
        self.property = make_property(data, scalars)


def make_property(data, scalars):
    """The C++ accuracy tests' transfer function (MakeProperty): five colours, three
    opacity peaks none of whose interior nodes is a colour node, unit distance a
    tenth of the diagonal."""
    from vtkmodules.vtkRenderingCore import vtkColorTransferFunction, vtkVolumeProperty
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction

    lo, hi = data.GetPointData().GetArray(scalars).GetRange()
    span = hi - lo if hi > lo else 1.0
    color = vtkColorTransferFunction()
    for f, r, g, b in ((0.0, 0.05, 0.15, 0.6), (0.25, 0.0, 0.7, 0.9), (0.5, 0.2, 0.85, 0.2),
                       (0.75, 1.0, 0.85, 0.1), (1.0, 0.9, 0.1, 0.05)):
        color.AddRGBPoint(lo + f * span, r, g, b)
    opacity = vtkPiecewiseFunction()
    for f, a in ((0.0, 0.0), (0.12, 0.0), (0.2, 0.5), (0.28, 0.0), (0.42, 0.02), (0.55, 0.7),
                 (0.62, 0.05), (0.8, 0.1), (0.88, 0.9), (0.95, 0.3), (1.0, 0.4)):
        opacity.AddPoint(lo + f * span, a)
    prop = vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(data.GetLength() / 10.0)
    prop.ShadeOff()
    prop.SetInterpolationTypeToLinear()
    return prop


# ---------------------------------------------------------------------------
# scenes


class Scene:
    """One scene's settings; the camera as a vtkCamera would be set."""

    def __init__(self, seed, index, mesh, kind):
        self.seed, self.index, self.mesh, self.kind = seed, index, mesh, kind
        self.parallel = False
        self.blend = "composite"
        self.association = "point"
        self.size = (64, 64)
        self.position = self.focal = self.view_up = None
        self.view_angle = 30.0
        self.parallel_scale = 1.0
        self.clipping = (0.1, 10.0)

    def key(self):
        return (self.mesh, self.association, self.blend)

    def describe(self):
        f = lambda v: "(" + ", ".join(f"{x:.17g}" for x in v) + ")"
        projection = (f"parallel, scale {self.parallel_scale:.17g}" if self.parallel else
                      f"perspective, view angle {self.view_angle:.6g}")
        return (f"{self.mesh}, {self.kind}, {self.blend}, {self.association} scalars, "
                f"{self.size[0]}x{self.size[1]}, {projection}; position {f(self.position)}, "
                f"focal point {f(self.focal)}, view up {f(self.view_up)}, clipping range "
                f"{f(self.clipping)}")

    def command(self):
        return f"tetvolume sweep --seed {self.seed} --scene {self.index} --save out/sweep"


def _unit(rng):
    v = rng.normal(size=3)
    return v / np.linalg.norm(v)


def _view_up(rng, direction):
    while True:
        up = _unit(rng)
        if abs(float(np.dot(up, direction))) < 0.9:
            return up


def make_scene(seed, index, meshes):
    """Scene ``index`` of ``seed``; ``meshes`` maps a name to its :class:`Mesh` (loaded on
    demand: a callable name -> Mesh)."""
    rng = np.random.default_rng([seed, index])
    kind = KINDS[index % len(KINDS)]
    name = list(MESHES)[int(rng.integers(len(MESHES)))]
    scene = Scene(seed, index, name, kind)
    scene.parallel = bool(rng.random() < (0.7 if kind == "axis" else 0.35))
    scene.blend = "maximum" if rng.random() < 0.3 else "composite"
    scene.association = "cell" if rng.random() < 0.3 else "point"
    scene.size = (int(rng.integers(64, 97)), int(rng.integers(64, 97)))
    scene.view_angle = float(rng.uniform(20.0, 50.0))
    mesh = meshes(name)
    r = mesh.radius
    scale = max(float(np.max(np.abs(mesh.hi))), float(np.max(np.abs(mesh.lo))), r)

    if kind in ("random", "axis"):
        if kind == "random":
            direction = _unit(rng)
            focal = mesh.center + 0.3 * r * rng.uniform(-1.0, 1.0, 3)
            up = _view_up(rng, direction)
        else:
            axis = int(rng.integers(3))
            direction = np.zeros(3)
            direction[axis] = 1.0 if rng.random() < 0.5 else -1.0
            focal = mesh.center.copy()
            if rng.random() < 0.5:  # through a vertex: a pixel row lies in its layer
                focal = mesh.points[int(rng.integers(len(mesh.points)))].copy()
                focal[axis] = mesh.center[axis]
                scene.size = tuple(s | 1 for s in scene.size)
            up = np.zeros(3)
            up[(axis + 1 + int(rng.integers(2))) % 3] = 1.0
        dist = float(rng.uniform(1.3, 4.0)) * r
        position = focal + dist * direction
        scene.parallel_scale = float(rng.uniform(0.5, 1.1)) * r
        scene.clipping = (max(dist - 1.5 * r, 1e-3 * r), dist + 1.5 * r)
    else:
        if kind == "inside":
            tet = mesh.tets[int(rng.integers(len(mesh.tets)))]
            w = rng.dirichlet(np.ones(4))
            position = w @ mesh.points[tet]
        elif kind == "boundary":
            face = mesh.boundary_faces[int(rng.integers(len(mesh.boundary_faces)))]
            w = rng.dirichlet(np.ones(3))
            position = w @ mesh.points[face]
            if rng.random() < 0.5:
                position = position + float(rng.uniform(1e-9, 1e-6)) * scale * _unit(rng)
        elif kind == "vertex":
            if rng.random() < 0.5:
                ids = mesh.boundary_faces.ravel()
                position = mesh.points[ids[int(rng.integers(len(ids)))]].copy()
            else:
                position = mesh.points[int(rng.integers(len(mesh.points)))].copy()
        else:  # edge
            tet = mesh.tets[int(rng.integers(len(mesh.tets)))]
            a, b = rng.choice(4, size=2, replace=False)
            position = 0.5 * (mesh.points[tet[a]] + mesh.points[tet[b]])
        if rng.random() < 0.7:  # look at somewhere in the mesh's box
            focal = mesh.lo + rng.random(3) * (mesh.hi - mesh.lo)
        else:
            focal = position + r * _unit(rng)
        direction = position - focal
        if np.linalg.norm(direction) < 1e-3 * r:
            focal = position - r * _unit(rng)
            direction = position - focal
        direction /= np.linalg.norm(direction)
        up = _view_up(rng, direction)
        scene.parallel_scale = float(rng.uniform(0.2, 0.8)) * r
        scene.clipping = (float(10.0 ** rng.uniform(-4.0, -2.0)) * r, 2.5 * r)
    scene.position = tuple(float(x) for x in position)
    scene.focal = tuple(float(x) for x in focal)
    scene.view_up = tuple(float(x) for x in up)
    scene.clipping = tuple(float(x) for x in scene.clipping)
    return scene


def apply_camera(camera, scene):
    camera.SetParallelProjection(scene.parallel)
    camera.SetPosition(*scene.position)
    camera.SetFocalPoint(*scene.focal)
    camera.SetViewUp(*scene.view_up)
    camera.OrthogonalizeViewUp()
    camera.SetViewAngle(scene.view_angle)
    camera.SetParallelScale(scene.parallel_scale)
    camera.SetClippingRange(*scene.clipping)


# ---------------------------------------------------------------------------
# rendering and comparing


class Renderers:
    """A window per mapper for the current (mesh, scalars, blend); remade when that changes."""

    def __init__(self):
        self._key = None
        self._windows = {}

    def _setup(self, mesh, scene):
        from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow, vtkVolume

        from . import render

        self.close()
        for method in METHODS:
            mapper = render.mapper_class(method)()
            mapper.SetInputData(mesh.data)
            render.select_mapper_scalars(mapper, scene.association, self._array(mesh, scene))
            if scene.blend == "maximum":
                mapper.SetBlendModeToMaximumIntensity()
            if hasattr(mapper, "SetOpacityThreshold"):
                mapper.SetOpacityThreshold(1.0)  # the reference never stops a ray early
            window = vtkRenderWindow()
            window.SetOffScreenRendering(1)
            window.SetMultiSamples(0)
            renderer = vtkRenderer()
            renderer.SetBackground(0.0, 0.0, 0.0)
            window.AddRenderer(renderer)
            volume = vtkVolume()
            volume.SetMapper(mapper)
            volume.SetProperty(mesh.property)
            renderer.AddVolume(volume)
            self._windows[method] = (window, renderer, mapper, volume)
        self._key = (mesh.name, scene.association, scene.blend)

    @staticmethod
    def _array(mesh, scene):
        return mesh.point_scalars if scene.association == "point" else mesh.cell_scalars

    def render(self, mesh, scene, method):
        """The mapper's picture over black, (h, w, 3) uint8, top row first."""
        from vtkmodules.util.numpy_support import vtk_to_numpy
        from vtkmodules.vtkCommonCore import vtkUnsignedCharArray

        if self._key != (mesh.name, scene.association, scene.blend):
            self._setup(mesh, scene)
        window, renderer, mapper, _ = self._windows[method]
        window.SetSize(*scene.size)
        apply_camera(renderer.GetActiveCamera(), scene)
        window.Render()
        error = mapper.GetLastInputError()
        if error:
            raise InputError(f"{mesh.name}: {method}: {error}")
        w, h = window.GetSize()
        arr = vtkUnsignedCharArray()
        window.GetPixelData(0, 0, w - 1, h - 1, 0, arr, 0)
        return np.ascontiguousarray(vtk_to_numpy(arr).reshape(h, w, 3)[::-1])

    def close(self):
        for window, renderer, mapper, volume in self._windows.values():
            renderer.RemoveVolume(volume)
            mapper.ReleaseGraphicsResources(window)
            window.Finalize()
        self._windows = {}
        self._key = None


def render_reference(mesh, scene, exact_rays=False):
    """vtkTetVolumeReference's picture over black, (h, w, 3) uint8, top row first.  Its
    rays are the mappers' float rays (MatchMapperRounding), so a ray within float rounding
    of a plane of faces falls on the side theirs does; ``exact_rays``: the exact pixel rays
    in double precision instead."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkRenderingCore import vtkCamera

    camera = vtkCamera()
    apply_camera(camera, scene)
    ref = _wrapped.vtkTetVolumeReference()
    ref.SetInputData(mesh.data)
    ref.SetScalarArrayName(Renderers._array(mesh, scene))
    ref.SetScalarMode(3 if scene.association == "point" else 4)  # VTK_SCALAR_MODE_USE_*_FIELD_DATA
    ref.SetBlendMode(1 if scene.blend == "maximum" else 0)
    ref.SetProperty(mesh.property)
    ref.SetCamera(camera)
    ref.SetSize(*scene.size)
    ref.SetMatchMapperRounding(not exact_rays)
    if not ref.Render():
        raise InputError(f"{mesh.name}: the reference did not render")
    rgb = vtkImageData()
    _wrapped.vtkTetVolumeReference.CompositeOverBackground(ref.GetOutput(), (0.0, 0.0, 0.0), rgb)
    w, h = scene.size
    img = vtk_to_numpy(rgb.GetPointData().GetScalars()).reshape(h, w, 3)
    return np.ascontiguousarray(img[::-1])


def compare(image, reference):
    """(PSNR in dB over RGB, as images.compare gives it; largest channel error 0..255;
    pixels off by > 4/255)."""
    from .images import compare as compare_images

    c = compare_images(image, reference)
    d = np.abs(image.astype(np.float64) - reference.astype(np.float64))
    return c.psnr, float(d.max()), int(np.count_nonzero(d.max(axis=2) > 4.0))


# ---------------------------------------------------------------------------
# the sweep


def select_scenes(seed, count, meshes_wanted, kinds_wanted, load):
    scenes = []
    for index in range(count):
        rng = np.random.default_rng([seed, index])
        name = list(MESHES)[int(rng.integers(len(MESHES)))]
        kind = KINDS[index % len(KINDS)]
        if name in meshes_wanted and kind in kinds_wanted:
            scenes.append(make_scene(seed, index, load))
    return scenes


def run(scenes, load, methods=METHODS, save=None, progress=None, exact_rays=False):
    """Render and compare every scene; returns a list of result dicts (one per scene and
    method: scene, method, psnr, max, bad_pixels, fails), in the order of the scenes."""
    renderers = Renderers()
    results = []
    # Grouped by mesh and mapper settings, so each window is set up once per group.
    order = sorted(range(len(scenes)), key=lambda i: (scenes[i].key(), i))
    try:
        for n, i in enumerate(order):
            scene = scenes[i]
            mesh = load(scene.mesh)
            start = time.perf_counter()
            reference = render_reference(mesh, scene, exact_rays)
            for method in methods:
                image = renderers.render(mesh, scene, method)
                psnr, worst, bad = compare(image, reference)
                min_psnr, max_error = BOUNDS[method]
                results.append({"scene": scene, "method": method, "psnr": psnr, "max": worst,
                                "bad_pixels": bad,
                                "fails": psnr < min_psnr or worst > max_error})
                if save is not None:
                    _save(save, scene, method, image, reference)
            if progress is not None:
                progress(f"[{n + 1}/{len(scenes)}] scene {scene.index} ({scene.mesh}, "
                         f"{scene.kind}) {time.perf_counter() - start:.1f} s: " + ", ".join(
                             f"{r['method']} {r['psnr']:.1f} dB {r['max']:.0f}/255"
                             for r in results[-len(methods):]))
    finally:
        renderers.close()
    results.sort(key=lambda r: (r["scene"].index, METHODS.index(r["method"])))
    return results


def _save(folder, scene, method, image, reference):
    import os

    from .images import write_image

    os.makedirs(folder, exist_ok=True)
    stem = f"{folder}/seed{scene.seed}-scene{scene.index}"
    write_image(f"{stem}-{method}.png", image)
    write_image(f"{stem}-reference.png", reference)
    diff = np.abs(image.astype(np.int16) - reference.astype(np.int16)).astype(np.uint8)
    write_image(f"{stem}-{method}-diff.png", np.minimum(diff.astype(np.int32) * 16, 255).astype(np.uint8))


def summary(results):
    """Lines of a Markdown table: per camera kind and mapper, scenes, failing, worst PSNR,
    worst pixel, scenes with a pixel over 4/255."""
    lines = ["| kind | scenes | ray caster failing | worst dB | worst pixel | > 4/255 "
             "| cell projection failing | worst dB | worst pixel | > 4/255 |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for kind in KINDS + ("all",):
        row = [r for r in results if kind == "all" or r["scene"].kind == kind]
        if not row:
            continue
        cells = [f"**{kind}**" if kind == "all" else kind,
                 str(len({r['scene'].index for r in row}))]
        for method in METHODS:
            m = [r for r in row if r["method"] == method]
            if not m:
                cells += ["-"] * 4
                continue
            cells += [str(sum(r["fails"] for r in m)), f"{min(r['psnr'] for r in m):.1f}",
                      f"{max(r['max'] for r in m):.0f}/255",
                      str(sum(r["max"] > 4.0 for r in m))]
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def worst(results, n):
    """The n worst scenes, by their worst pixel (either mapper), then PSNR: a list of
    (scene, [its results])."""
    by_scene = {}
    for r in results:
        by_scene.setdefault(r["scene"].index, []).append(r)
    ranked = sorted(by_scene.values(), key=lambda rs: (-max(r["max"] for r in rs),
                                                        min(r["psnr"] for r in rs)))
    return [(rs[0]["scene"], rs) for rs in ranked[:n]]


def main(args):
    """``tetvolume sweep`` (arguments parsed by cli.py)."""
    loaded = {}

    def load(name):
        if name not in loaded:
            loaded[name] = Mesh(name, args.data)
        return loaded[name]

    for name in args.meshes:
        if name not in MESHES:
            raise InputError(f"--meshes {name}: not one of {', '.join(MESHES)}")
    for kind in args.kinds:
        if kind not in KINDS:
            raise InputError(f"--kinds {kind}: not one of {', '.join(KINDS)}")
    if args.scene is not None:
        scenes = [make_scene(args.seed, args.scene, load)]
    else:
        scenes = select_scenes(args.seed, args.count, args.meshes, args.kinds, load)
    say = None if args.quiet else (lambda text: print(text, flush=True))
    start = time.perf_counter()
    results = run(scenes, load, save=args.save, progress=say,
                  exact_rays=getattr(args, "exact_rays", False))
    print(f"\nseed {args.seed}: {len(scenes)} scenes in {time.perf_counter() - start:.0f} s")
    print("\n".join(summary(results)))
    print(f"\nthe worst scenes (PSNR, worst pixel, pixels off by more than 4/255):")
    for scene, rs in worst(results, args.worst):
        verdicts = "; ".join(f"{r['method']} {r['psnr']:.1f} dB, {r['max']:.0f}/255, "
                             f"{r['bad_pixels']} px{' FAILS' if r['fails'] else ''}" for r in rs)
        print(f"- scene {scene.index}: {verdicts}\n  {scene.describe()}\n  {scene.command()}")
    fails = sum(r["fails"] for r in results)
    if args.max_error is not None:
        over = [r for r in results if r["max"] > args.max_error]
        if over:
            print(f"{len(over)} results have a pixel over {args.max_error:g}/255", file=sys.stderr)
            return 1
    return 1 if (args.check and fails) else 0
