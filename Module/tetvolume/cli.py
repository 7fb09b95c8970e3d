"""The ``tetvolume`` command line (also ``python -m tetvolume``).

Subcommands::

    tetvolume render INPUT [INPUT2] -o OUT.png|OUT.exr [options]
    tetvolume tetrahedralize SURFACE -o MESH.vtu [--quality R] [--max-volume V] [--field F]
    tetvolume compare A.png B.png [--diff D.png]
    tetvolume demo --data DIR --out DIR
    tetvolume bench ...          (tetvolume/bench/; 'tetvolume bench --help')
    tetvolume sweep [--seed S] [--count N] [--scene I] ...

Errors in what the user gave (missing files, unknown arrays, unreadable
formats, input that is not a volume, a bad option value) print one line on
stderr, ``tetvolume <command>: error: <what is wrong>``, and exit with status
1 (2 for command-line usage errors), without a traceback.  Set
``TETVOLUME_DEBUG=1`` to get tracebacks for unexpected errors.
"""

import argparse
import os
import sys

from . import __version__
from .errors import InputError, TetVolumeError

PROG = "tetvolume"


class _Parser(argparse.ArgumentParser):
    """argparse that reports a usage error as one line (plus a pointer to --help)."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message} (see '{self.prog} --help')\n")


def _positive_int(text):
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a whole number") from None
    if value <= 0:
        raise argparse.ArgumentTypeError(f"{value} is not positive")
    return value


def _finite_float(text):
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a number") from None
    if value != value or value in (float("inf"), float("-inf")):
        raise argparse.ArgumentTypeError(f"'{text}' is not a finite number")
    return value


def _unit_float(text):
    value = _finite_float(text)
    if not 0.0 <= value <= 1.0:
        raise argparse.ArgumentTypeError(f"{value} is not between 0 and 1")
    return value


def _build_parser():
    from .render import METHODS

    parser = _Parser(
        prog=PROG,
        description="GPU volume rendering of tetrahedral meshes (TetVolume, a VTK module).",
        epilog="Run 'tetvolume COMMAND --help' for each command's options.")
    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)

    # render -----------------------------------------------------------------
    p = sub.add_parser(
        "render", help="render a volume mesh headless to a PNG or EXR image",
        description="Render a volume mesh offscreen and write the image. INPUT is a .vtu, a "
                    "legacy .vtk, an Exodus II file (.e .ex2 .exo; all blocks merged) or the grid "
                    "(xyz) file of a PLOT3D pair whose solution (q) file is INPUT2. Prints the "
                    "mesh size, the tets after tetrahedralization, the time to the first frame "
                    "and the GPU bytes per tet.",
        epilog="An .exr output holds float RGBA with premultiplied alpha: the volume alone "
               "(the frame is rendered over black and over white; alpha = 1 - (white - black)), "
               "so --background does not apply to it.")
    p.add_argument("input", metavar="INPUT", help="the mesh file (or PLOT3D grid file)")
    p.add_argument("input2", metavar="INPUT2", nargs="?", help="the PLOT3D solution (q) file")
    p.add_argument("-o", "--output", required=True, metavar="OUT",
                   help="the image to write: .png (8-bit RGB) or .exr (float RGBA, premultiplied)")
    p.add_argument("--method", choices=METHODS, default="raycast",
                   help="raycast: tetvolume.vtkGPUTetraRayCastMapper (default); projection: "
                        "tetvolume.vtkGPUCellProjectionMapper; vtk-pt: VTK's "
                        "vtkProjectedTetrahedraMapper; vtk-zsweep: VTK's "
                        "vtkUnstructuredGridVolumeZSweepMapper")
    p.add_argument("--scalars", metavar="NAME",
                   help="the point or cell array to render (default: the active scalars, else the "
                        "first array); multi-component arrays are rendered by magnitude")
    p.add_argument("--cmap", default="viridis", metavar="NAME",
                   help="a matplotlib colormap name (default viridis)")
    p.add_argument("--opacity", default="linear", metavar="PRESET",
                   help="a pyvista opacity preset (linear, linear_r, geom, geom_r, sigmoid, "
                        "sigmoid_1..sigmoid_20, foreground, ...), a number in [0, 1], or "
                        "comma-separated values spread over the colormap (default linear)")
    p.add_argument("--clim", nargs=2, type=_finite_float, metavar=("LO", "HI"),
                   help="the scalar range the colormap spans (default: the data's range)")
    p.add_argument("--unit-distance", type=_finite_float, metavar="D",
                   help="the opacity unit distance (default: length / (cbrt(points) - 1))")
    p.add_argument("--blending", choices=("composite", "maximum"), default="composite",
                   help="composite (default) or maximum intensity")
    p.add_argument("--size", nargs=2, type=_positive_int, default=(512, 512), metavar=("W", "H"),
                   help="image size in pixels (default 512 512)")
    p.add_argument("--azimuth", type=_finite_float, default=0.0, metavar="A",
                   help="turn the camera A degrees about the view up (default 0)")
    p.add_argument("--elevation", type=_finite_float, default=0.0, metavar="E",
                   help="turn the camera E degrees up (default 0)")
    p.add_argument("--zoom", type=_finite_float, default=1.0, metavar="Z",
                   help="zoom factor after fitting the mesh (default 1)")
    p.add_argument("--parallel", action="store_true", help="parallel projection")
    p.add_argument("--background", nargs=3, type=_unit_float, default=(0.0, 0.0, 0.0),
                   metavar=("R", "G", "B"), help="background colour, 0 to 1 (default black)")
    p.add_argument("--clip", nargs=6, type=_finite_float, action="append", default=[],
                   metavar=("OX", "OY", "OZ", "NX", "NY", "NZ"),
                   help="a clipping plane through (OX, OY, OZ) keeping the side its normal "
                        "(NX, NY, NZ) points to; up to 6, repeat the option (TetVolume "
                        "methods only)")
    p.add_argument("--shade", action="store_true",
                   help="light the volume (Blinn-Phong, each tet's scalar gradient as the normal; "
                        "point scalars), exactly")
    p.add_argument("--lights", choices=("headlight", "kit"), default="headlight",
                   help="with --shade: a headlight (default) or VTK's light kit")
    p.add_argument("--ambient", type=_unit_float, default=0.1, metavar="A",
                   help="with --shade: ambient coefficient, 0 to 1 (default 0.1)")
    p.add_argument("--diffuse", type=_unit_float, default=0.7, metavar="D",
                   help="with --shade: diffuse coefficient, 0 to 1 (default 0.7)")
    p.add_argument("--specular", type=_unit_float, default=0.2, metavar="S",
                   help="with --shade: specular coefficient, 0 to 1 (default 0.2)")
    p.add_argument("--specular-power", type=_finite_float, default=10.0, metavar="P",
                   help="with --shade: specular power, 1 to 128 (default 10)")
    p.add_argument("--function", type=int, default=153, metavar="N",
                   help="the PLOT3D function to compute (default 153, velocity magnitude; "
                        "100 density, 110 pressure, 120 temperature, ...)")
    p.add_argument("--quiet", action="store_true", help="no progress messages")
    p.set_defaults(run=_cmd_render)

    # tetrahedralize ---------------------------------------------------------
    from .tetrahedralize import FIELD_HELP

    fields = "; ".join(f"{k}: {v}" for k, v in FIELD_HELP.items())
    p = sub.add_parser(
        "tetrahedralize", help="make a tetrahedral mesh from a closed surface (TetGen)",
        description="Tetrahedralize a closed, manifold, non-self-intersecting surface (STL, PLY, "
                    "OBJ, VTP) with TetGen and write the mesh with a scalar field to render.")
    p.add_argument("surface", metavar="SURFACE", help="the closed surface")
    p.add_argument("-o", "--output", required=True, metavar="MESH",
                   help="the mesh to write (.vtu, or legacy .vtk)")
    p.add_argument("--quality", type=_finite_float, default=2.0, metavar="R",
                   help="radius-edge ratio bound, TetGen's -q (> 1; smaller is finer and better "
                        "shaped; default 2.0)")
    p.add_argument("--max-volume", type=_finite_float, metavar="V",
                   help="largest tet volume, TetGen's -a (default: no bound); TetGen's mesh "
                        "optimization may leave a few tets a little larger")
    p.add_argument("--field", default="distance", metavar="F",
                   help=f"point scalars to add (default distance): {fields}; none: no field")
    p.add_argument("--quiet", action="store_true", help="no progress messages")
    p.set_defaults(run=_cmd_tetrahedralize)

    # compare ----------------------------------------------------------------
    p = sub.add_parser(
        "compare", help="PSNR, RMSE and max error between two images (OpenImageIO)",
        description="Compare two images of the same size with OpenImageIO: PSNR (dB), RMSE and "
                    "the largest error, on values scaled to [0, 1], over all channels.")
    p.add_argument("a", metavar="A", help="the first image")
    p.add_argument("b", metavar="B", help="the second image")
    p.add_argument("--diff", metavar="D", help="write |A - B| to this image")
    p.add_argument("--diff-scale", type=_finite_float, default=1.0, metavar="S",
                   help="multiply the difference image by S (default 1) to make small errors visible")
    p.add_argument("--min-psnr", type=_finite_float, metavar="DB",
                   help="exit with status 1 if the PSNR is below DB")
    p.set_defaults(run=_cmd_compare)

    # demo -------------------------------------------------------------------
    p = sub.add_parser(
        "demo", help="render the LOX post with each mapper, side by side",
        description="Render the NASA LOX post (DIR/lox-post/postxyz.bin + postq.bin, PLOT3D "
                    "function 153, velocity magnitude) with vtkGPUTetraRayCastMapper, "
                    "vtkGPUCellProjectionMapper (when built) and VTK's "
                    "vtkProjectedTetrahedraMapper, with one fixed transfer function, into "
                    "OUT/lox-raycast.png, OUT/lox-projection.png, OUT/lox-vtk-pt.png and "
                    "OUT/lox-side-by-side.png; prints each one's time to first frame and the "
                    "time of a following frame.")
    p.add_argument("--data", default="Data", metavar="DIR", help="the data folder (default Data)")
    p.add_argument("--out", default="out", metavar="DIR",
                   help="where the images go (created; default out)")
    p.add_argument("--size", nargs=2, type=_positive_int, default=(512, 512), metavar=("W", "H"),
                   help="image size (default 512 512)")
    p.add_argument("--quiet", action="store_true", help="no progress messages")
    p.set_defaults(run=_cmd_demo)

    # sweep ------------------------------------------------------------------
    from .sweep import KINDS, MESHES

    p = sub.add_parser(
        "sweep", help="random cameras, both mappers against the exact reference",
        description="Render seeded random scenes (camera kinds: " + ", ".join(KINDS) + ") with "
                    "vtkGPUTetraRayCastMapper and vtkGPUCellProjectionMapper and compare each "
                    "with vtkTetVolumeReference; print a table per kind and the worst scenes, "
                    "each with the command that renders it again (see tetvolume/sweep.py).")
    p.add_argument("--data", default="Data", metavar="DIR", help="the data folder (default Data)")
    p.add_argument("--seed", type=int, default=1, metavar="S", help="the seed (default 1)")
    p.add_argument("--count", type=_positive_int, default=300, metavar="N",
                   help="scenes 0..N-1 of the seed (default 300), less those --meshes and "
                        "--kinds leave out")
    p.add_argument("--scene", type=int, metavar="I", help="render scene I of the seed only")
    p.add_argument("--meshes", nargs="+", default=list(MESHES), metavar="NAME",
                   help="the meshes to keep (default all: " + " ".join(MESHES) + ")")
    p.add_argument("--kinds", nargs="+", default=list(KINDS), metavar="KIND",
                   help="the camera kinds to keep (default all)")
    p.add_argument("--save", metavar="DIR", help="write each mapper's, the reference's and the "
                   "difference's picture (x16) into DIR")
    p.add_argument("--worst", type=int, default=10, metavar="N",
                   help="list the N worst results (default 10)")
    p.add_argument("--check", action="store_true",
                   help="exit with status 1 when a scene fails the issues' bounds")
    p.add_argument("--max-error", type=_finite_float, metavar="E",
                   help="exit with status 1 when a pixel is off by more than E/255")
    p.add_argument("--quiet", action="store_true", help="no line per scene")
    p.add_argument("--exact-rays", action="store_true",
                   help="the reference casts the exact pixel rays, not the mappers' float ones "
                        "(which decide ties within float rounding of a face's plane as they do)")
    p.set_defaults(run=_cmd_sweep)

    # bench (arguments are passed through; see _run_bench) -------------------
    sub.add_parser("bench", add_help=False,
                   help="benchmarks (tetvolume/bench/; 'tetvolume bench --help' for its options)")
    return parser


# ---------------------------------------------------------------------------
# render


def _cmd_render(args):
    from . import readers, render, transfer
    from ._vtkutil import ProgressPrinter, captured_vtk_messages
    from .images import write_image

    out_ext = os.path.splitext(args.output)[1].lower()
    if out_ext not in (".png", ".exr"):
        raise InputError(f"{args.output}: the output must be a .png or .exr file")
    out_dir = os.path.dirname(os.path.abspath(args.output))
    if not os.path.isdir(out_dir):
        raise InputError(f"{args.output}: the folder {out_dir} does not exist")
    if max(args.size) > 16384:
        raise InputError(f"--size {args.size[0]} {args.size[1]}: at most 16384 pixels a side")
    if args.zoom <= 0:
        raise InputError(f"--zoom {args.zoom}: must be positive")
    if args.unit_distance is not None and args.unit_distance <= 0:
        raise InputError(f"--unit-distance {args.unit_distance}: must be positive")
    _check_clip(args.clip, args.method)
    if not 1.0 <= args.specular_power <= 128.0:
        raise InputError(f"--specular-power {args.specular_power:g}: must be from 1 to 128")
    require_opengl()

    progress = ProgressPrinter(enabled=not args.quiet)
    data = readers.read_dataset(args.input, args.input2, function=args.function, progress=progress)
    readers.check_volumetric(data, args.input)
    assoc, name = readers.select_scalars(data, args.scalars, args.input)
    data, name = render.with_scalar_magnitude(data, assoc, name)
    values = render.scalar_values(data, assoc, name)
    clim = transfer.resolve_clim(args.clim, values)
    if clim[1] < clim[0]:
        raise InputError(f"--clim {clim[0]:g} {clim[1]:g}: LO must not be above HI")
    unit = args.unit_distance or transfer.default_opacity_unit_distance(data)
    transfer.check_cmap(args.cmap)
    try:
        lut = transfer.make_lookup_table(cmap=args.cmap, opacity=transfer.parse_opacity(args.opacity),
                                         clim=clim)
    except (ValueError, TypeError, KeyError) as e:
        raise InputError(f"--opacity {args.opacity}: {' '.join(str(e).split())}") from None
    prop = transfer.make_volume_property(lut, unit, ambient=args.ambient, diffuse=args.diffuse,
                                         specular=args.specular,
                                         specular_power=args.specular_power, shade=args.shade)

    print(f"input: {_describe(data, args.input, args.input2)}")
    lo, hi = _finite_range(values)
    print(f"scalars: {assoc} array '{name}', range {lo:.6g} to {hi:.6g}; colormap {args.cmap} over "
          f"{clim[0]:.6g} to {clim[1]:.6g}, opacity {args.opacity}, unit distance {unit:.4g}")
    scene = render.OffscreenScene(data, args.method, prop, assoc, name, size=args.size,
                                  background=args.background, blending=args.blending,
                                  lights=args.lights, progress=progress)
    try:
        scene.set_clip_planes(args.clip)
        scene.set_view(args.azimuth, args.elevation, args.zoom, args.parallel)
        progress.say(f"rendering the first frame with {scene.mapper.GetClassName()} "
                     "(mesh preparation, upload, shaders)")
        if scene.mapper.IsA("vtkTetVolumeMapper"):
            progress.watch(scene.mapper, "preparing the mesh")
        with captured_vtk_messages() as messages:
            ms = scene.render()
        error = scene.input_error() or messages.first_error()
        if error:
            raise InputError(f"{args.input}: cannot render it: {error.replace('Cannot render this input: ', '')}")
        print(f"method: {args.method} ({scene.mapper.GetClassName()})")
        print(f"tets after tetrahedralization: {scene.number_of_tets():,}")
        print(f"time to first frame: {ms:.1f} ms")
        bpt = scene.gpu_bytes_per_tet()
        print("GPU bytes per tet: " + (f"{bpt:.1f}" if bpt is not None else
                                        "n/a (not a TetVolume mapper)"))
        if out_ext == ".exr":
            with captured_vtk_messages():
                image = scene.render_premultiplied_rgba()
            write_image(args.output, image, premultiplied_alpha=True)
            kind = "float RGBA, premultiplied alpha"
        else:
            write_image(args.output, scene.read_rgb())
            kind = "8-bit RGB"
        print(f"wrote {args.output} ({args.size[0]}x{args.size[1]}, {kind})")
    finally:
        scene.close()
    return 0


def _check_clip(planes, method):
    """--clip: at most 6 planes, each with a normal, and only for a TetVolume mapper."""
    from .render import mapper_class

    if not planes:
        return
    if len(planes) > 6:
        raise InputError(f"--clip given {len(planes)} times: at most 6 clipping planes")
    for plane in planes:
        if not any(plane[3:]):
            raise InputError(f"--clip {' '.join(f'{v:g}' for v in plane)}: the normal is zero")
    if not mapper_class(method)().IsA("vtkTetVolumeMapper"):
        raise InputError(f"--clip with --method {method}: VTK's unstructured grid mappers ignore "
                         "clipping planes; use raycast or projection")


def _finite_range(values):
    import numpy as np

    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    return (float(v.min()), float(v.max())) if v.size else (float("nan"), float("nan"))


def _describe(data, path, path2=None):
    files = os.path.basename(path) + (f" + {os.path.basename(path2)}" if path2 else "")
    return (f"{files}: {data.GetClassName()}, {data.GetNumberOfPoints():,} points, "
            f"{data.GetNumberOfCells():,} cells")


def require_opengl():
    """Fail in one line, saying what to install, when no OpenGL context can be made.

    Without an X display, vtkRenderWindow() is TetVolume's headless window
    (EGL or OSMesa, see vtkTetHeadlessRenderWindow); with one, VTK's X window,
    which needs no check.
    """
    from vtkmodules.vtkRenderingCore import vtkRenderWindow

    from . import vtkRenderingTetVolume as wrapped

    window = vtkRenderWindow()
    if not isinstance(window, wrapped.vtkTetHeadlessRenderWindow):
        return
    window.AddObserver("ErrorEvent", lambda *_: None)  # said below, as one line
    if not window.InitializeContext():
        raise TetVolumeError(window.GetPlatformError())
    window.Finalize()


# ---------------------------------------------------------------------------
# tetrahedralize


def _cmd_tetrahedralize(args):
    from ._vtkutil import ProgressPrinter
    from .tetrahedralize import tetrahedralize_file

    ext = os.path.splitext(args.output)[1].lower()
    if ext not in (".vtu", ".vtk"):
        raise InputError(f"{args.output}: the mesh is written as .vtu or .vtk")
    progress = ProgressPrinter(enabled=not args.quiet)
    progress.say(f"tetrahedralizing {args.surface} with TetGen (quality {args.quality:g}"
                 + (f", max volume {args.max_volume:g}" if args.max_volume else "") + ")")
    grid, seconds = tetrahedralize_file(args.surface, args.output, quality=args.quality,
                                        max_volume=args.max_volume, field=args.field,
                                        progress=progress)
    print(f"tetrahedra: {grid.n_cells:,}, points: {grid.n_points:,} ({seconds:.2f} s)")
    if grid.active_scalars_name:
        v = grid.active_scalars
        print(f"field: {grid.active_scalars_name}, range {v.min():.6g} to {v.max():.6g}")
    print(f"wrote {args.output}")
    return 0


# ---------------------------------------------------------------------------
# compare


def _cmd_compare(args):
    from .images import compare, difference_image, write_image

    result = compare(args.a, args.b)
    print(f"size: {result.width}x{result.height}, {result.channels} channels")
    print(f"PSNR: {'inf' if result.psnr == float('inf') else f'{result.psnr:.2f}'} dB")
    print(f"RMSE: {result.rmse:.6f}")
    print(f"max error: {result.max_error:.6f} ({result.max_error_8bit:.1f}/255) at x={result.max_pixel[0]} "
          f"y={result.max_pixel[1]}")
    print(f"mean error: {result.mean_error:.6f}")
    if args.diff:
        write_image(args.diff, difference_image(args.a, args.b, scale=args.diff_scale))
        print(f"wrote {args.diff}")
    if args.min_psnr is not None and result.psnr < args.min_psnr:
        print(f"{PROG} compare: PSNR {result.psnr:.2f} dB is below {args.min_psnr:g} dB",
              file=sys.stderr)
        return 1
    return 0


# ---------------------------------------------------------------------------
# demo


def _cmd_demo(args):
    from ._vtkutil import ProgressPrinter
    from .demo import run_demo

    require_opengl()
    run_demo(args.data, args.out, size=tuple(args.size),
             progress=ProgressPrinter(enabled=not args.quiet))
    return 0


# ---------------------------------------------------------------------------
# sweep


def _cmd_sweep(args):
    from .sweep import main as sweep_main

    return sweep_main(args)


# ---------------------------------------------------------------------------
# bench


def _run_bench(argv):
    """``tetvolume bench ARGS...``: ``tetvolume.bench.main(ARGS)``, arguments passed through."""
    from .bench import main as bench_main

    try:
        result = bench_main(list(argv))
    except SystemExit as e:  # the argparse inside bench.main
        code = e.code
        if isinstance(code, str):
            print(code, file=sys.stderr)
        return code if isinstance(code, int) else (0 if code is None else 1)
    return int(result or 0)


# ---------------------------------------------------------------------------


def main(argv=None):
    """Run the command line; returns the exit status."""
    argv = list(sys.argv[1:] if argv is None else argv)
    command = "bench" if argv[:1] == ["bench"] else None
    try:
        if command == "bench":
            return _run_bench(argv[1:])
        parser = _build_parser()
        args = parser.parse_args(argv)
        if args.command is None:
            parser.print_help()
            return 2
        command = args.command
        return args.run(args)
    except TetVolumeError as e:
        _fail(command, e)
        return 1
    except KeyboardInterrupt:
        print(f"{PROG}: interrupted", file=sys.stderr)
        return 130
    except OSError as e:
        _fail(command, f"{e.filename + ': ' if getattr(e, 'filename', None) else ''}{e.strerror or e}")
        return 1
    except Exception as e:  # an error of ours: say what, keep it to one line
        if os.environ.get("TETVOLUME_DEBUG"):
            raise
        _fail(command, f"internal error: {type(e).__name__}: {' '.join(str(e).split())} "
                       "(set TETVOLUME_DEBUG=1 for the traceback)")
        return 1


def _fail(command, message):
    where = f"{PROG} {command}" if command else PROG
    text = " ".join(str(message).split())
    print(f"{where}: error: {text}", file=sys.stderr, flush=True)


if __name__ == "__main__":
    sys.exit(main())
