"""The ``tetvolume`` command line, run as ``python -m tetvolume`` in a subprocess."""

import re
import subprocess
import sys
import types

import numpy as np
import pytest
from conftest import environment, headless_problem, needs_display, needs_opengl

SMALL = ("--size", "160", "160")


def one_line_error(result, *phrases, rc=1):
    """The command failed with status rc and said one line on stderr, no traceback."""
    assert result.returncode == rc, (result.returncode, result.stdout, result.stderr)
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, f"expected one line on stderr, got:\n{result.stderr}"
    assert "Traceback" not in result.stderr
    for phrase in phrases:
        assert re.search(phrase, lines[0]), (phrase, lines[0])
    return lines[0]


def ok(result):
    assert result.returncode == 0, (result.returncode, result.stdout, result.stderr)
    return result.stdout


def stat(stdout, label):
    """The value printed after 'label: '."""
    m = re.search(rf"^{re.escape(label)}: (.+)$", stdout, re.M)
    assert m, f"no '{label}:' line in\n{stdout}"
    return m.group(1)


def read_rgb(path):
    from tetvolume.images import read_image

    return (np.clip(read_image(path)[..., :3], 0, 1) * 255 + 0.5).astype(np.uint8)


# ---------------------------------------------------------------------------
# help


@pytest.mark.parametrize("args", [["--help"], ["render", "--help"], ["tetrahedralize", "--help"],
                                  ["compare", "--help"], ["demo", "--help"], ["bench", "--help"]])
def test_help(run_cli, args):
    out = ok(run_cli(*args))
    assert "usage:" in out.lower()
    if args[0] == "render":
        for option in ("--method", "--scalars", "--cmap", "--opacity", "--clim", "--size",
                       "--azimuth", "--elevation", "--zoom", "--parallel", "--background",
                       "--function", "--quiet", "vtk-zsweep"):
            assert option in out, option


def test_no_command_prints_help(run_cli):
    r = run_cli()
    assert r.returncode == 2 and "usage:" in r.stdout


def test_usage_error_is_one_line(run_cli, spx_path, tmp_path):
    one_line_error(run_cli("render", spx_path, "-o", tmp_path / "x.png", "--method", "nope"),
                   "invalid choice", rc=2)
    one_line_error(run_cli("render", spx_path), "-o/--output", rc=2)
    one_line_error(run_cli("render", spx_path, "-o", tmp_path / "x.png", "--size", "0", "10"),
                   "not positive", rc=2)


# ---------------------------------------------------------------------------
# render: happy paths


@needs_display
def test_render_spx_png(run_cli, spx_path, tmp_path, check_baseline):
    out_png = tmp_path / "spx.png"
    out = ok(run_cli("render", spx_path, "-o", out_png, *SMALL, "--azimuth", "30",
                     "--elevation", "20", "--zoom", "1.3", "--cmap", "viridis",
                     "--opacity", "linear"))
    assert "2,896 points, 12,936 cells" in stat(out, "input")
    assert stat(out, "tets after tetrahedralization") == "12,936"
    assert float(stat(out, "time to first frame").split()[0]) > 0
    assert float(stat(out, "GPU bytes per tet")) > 0
    img = read_rgb(out_png)
    assert img.shape == (160, 160, 3) and img.max() > 50
    check_baseline(img, "python_cli_render_spx.png")


@needs_display
def test_render_plot3d_pair(run_cli, data_dir, tmp_path):
    out = ok(run_cli("render", data_dir / "blunt-fin" / "bluntfinxyz.bin",
                     data_dir / "blunt-fin" / "bluntfinq.bin", "--function", "120", "-o",
                     tmp_path / "bf.png", *SMALL, "--elevation", "-60", "--quiet"))
    assert "vtkStructuredGrid, 40,960 points" in stat(out, "input")
    assert "'Temperature'" in stat(out, "scalars")
    assert stat(out, "tets after tetrahedralization") == "187,318"  # 77 zero-volume tets dropped
    assert "reading" not in out  # --quiet: no progress
    assert read_rgb(tmp_path / "bf.png").max() > 30


@needs_display
def test_render_lox_default_function_shows_progress(run_cli, data_dir, tmp_path):
    out = ok(run_cli("render", data_dir / "lox-post" / "postxyz.bin",
                     data_dir / "lox-post" / "postq.bin", "-o", tmp_path / "lox.png",
                     "--size", "96", "96", "--elevation", "-50", "--opacity", "sigmoid_3"))
    assert "'VelocityMagnitude'" in stat(out, "scalars")  # function 153 by default
    assert stat(out, "tets after tetrahedralization") == "513,375"
    assert re.search(r"^reading postxyz\.bin: +100%$", out, re.M)  # VTK progress events


@needs_display
def test_render_vtu_exodus_and_all_camera_options(run_cli, spx_path, post_path, tmp_path):
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

    from tetvolume import readers
    from test_package import write_two_block_exodus

    vtu = tmp_path / "spx.vtu"
    w = vtkXMLUnstructuredGridWriter()
    w.SetFileName(str(vtu))
    w.SetInputData(readers.read_dataset(spx_path))
    assert w.Write() == 1
    out = ok(run_cli("render", vtu, "-o", tmp_path / "vtu.png", *SMALL, "--parallel",
                     "--background", "0.2", "0.2", "0.3", "--clim", "0.5", "2.0", "--azimuth",
                     "-40", "--elevation", "10", "--zoom", "1.5", "--cmap", "plasma",
                     "--opacity", "0,0.2,1", "--blending", "maximum", "--quiet"))
    assert stat(out, "tets after tetrahedralization") == "12,936"
    img = read_rgb(tmp_path / "vtu.png")
    assert np.abs(img[0, 0].astype(int) - (51, 51, 77)).max() <= 1  # the background

    exo = write_two_block_exodus(post_path, tmp_path / "post.exo")
    out = ok(run_cli("render", exo, "-o", tmp_path / "exo.png", *SMALL, "--scalars", "Pressure",
                     "--elevation", "-60", "--quiet"))
    assert "8,750 cells" in stat(out, "input")
    assert stat(out, "tets after tetrahedralization") == "8,750"
    assert read_rgb(tmp_path / "exo.png").max() > 30


@needs_display
@pytest.mark.parametrize("method", ["projection", "vtk-pt", "vtk-zsweep"])
def test_render_other_methods_agree_with_raycast(run_cli, post_path, tmp_path, method):
    from tetvolume.images import compare

    args = ("render", post_path, *SMALL, "--elevation", "-60", "--opacity", "sigmoid_4",
            "--quiet")
    out = ok(run_cli(*args, "-o", tmp_path / f"{method}.png", "--method", method))
    assert stat(out, "tets after tetrahedralization") == "8,750"
    assert stat(out, "method").startswith(method)
    if method.startswith("vtk-"):
        assert stat(out, "GPU bytes per tet").startswith("n/a")
    ok(run_cli(*args, "-o", tmp_path / "raycast.png"))
    result = compare(tmp_path / f"{method}.png", tmp_path / "raycast.png")
    # The projection mapper integrates exactly like the ray caster; VTK's two
    # approximate (no pre-integration, per-tet colour), so they only agree roughly.
    assert result.psnr >= (40.0 if method == "projection" else 22.0), str(result)


@needs_display
def test_render_exr_is_premultiplied_float_rgba(run_cli, post_path, tmp_path):
    """Composited over black and white, the EXR gives the PNGs rendered over black and white."""
    import OpenImageIO as oiio

    from tetvolume.images import compare, read_image

    args = ("render", post_path, *SMALL, "--elevation", "-60", "--cmap", "coolwarm", "--quiet")
    out = ok(run_cli(*args, "-o", tmp_path / "v.exr"))
    assert "float RGBA, premultiplied" in out
    ok(run_cli(*args, "-o", tmp_path / "black.png"))
    ok(run_cli(*args, "-o", tmp_path / "white.png", "--background", "1", "1", "1"))
    spec = oiio.ImageBuf(str(tmp_path / "v.exr")).spec()
    assert spec.format == oiio.FLOAT and spec.nchannels == 4 and spec.alpha_channel == 3
    rgba = read_image(tmp_path / "v.exr")
    rgb, alpha = rgba[..., :3], rgba[..., 3:]
    assert alpha.min() >= 0.0 and alpha.max() <= 1.0
    assert alpha[0, 0, 0] == 0.0 and alpha.max() > 0.3  # transparent corner, a visible volume
    assert np.all(rgb <= alpha + 1e-6)  # premultiplied
    over_black = rgb
    over_white = rgb + (1.0 - alpha)
    assert compare(over_black, tmp_path / "black.png").psnr >= 40.0
    assert compare(over_white, tmp_path / "white.png").psnr >= 40.0


# ---------------------------------------------------------------------------
# render: errors


def test_render_missing_file(run_cli, tmp_path):
    one_line_error(run_cli("render", tmp_path / "nope.vtu", "-o", tmp_path / "x.png"),
                   "nope.vtu: no such file")
    one_line_error(run_cli("render", tmp_path / "nope.bin", tmp_path / "q.bin",
                           "-o", tmp_path / "x.png"), "no such file")


def test_render_unknown_array(run_cli, spx_path, tmp_path):
    one_line_error(run_cli("render", spx_path, "-o", tmp_path / "x.png", "--scalars", "Nope"),
                   "no array named 'Nope'", "available: point 'scalars'")


@pytest.mark.parametrize("name, content, phrase", [
    ("junk.vtk", b"this is not VTK\n", "cannot read it as a legacy VTK file"),
    ("broken.vtk", b"# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                   b"POINTS 3 float\n1 2\n", "cannot read it as a legacy VTK file"),
    ("junk.vtu", bytes(range(256)) * 8, "cannot read it as a VTK XML file"),
    ("junk.exo", bytes(range(256)) * 8, "cannot read it as an Exodus II file"),
    ("fake.e", b"CDF\x01" + b"\0" * 64, "cannot read it as an Exodus II file"),
    ("notes.txt", b"hello\n", "unknown format"),
])
def test_render_unreadable_formats(run_cli, tmp_path, name, content, phrase):
    path = tmp_path / name
    path.write_bytes(content)
    one_line_error(run_cli("render", path, "-o", tmp_path / "x.png"), re.escape(name), phrase)


def test_render_bad_plot3d(run_cli, data_dir, tmp_path):
    xyz = data_dir / "lox-post" / "postxyz.bin"
    one_line_error(run_cli("render", xyz, "-o", tmp_path / "x.png"), "solution \\(q\\) file")
    one_line_error(run_cli("render", xyz, data_dir / "blunt-fin" / "bluntfinq.bin",
                           "-o", tmp_path / "x.png"), "cannot read it as a PLOT3D grid")
    one_line_error(run_cli("render", xyz, data_dir / "lox-post" / "postq.bin", "--function",
                           "7", "-o", tmp_path / "x.png"), "function 7")


def test_render_non_volumetric(run_cli, tmp_path):
    import pyvista

    pyvista.Sphere().save(tmp_path / "sphere.vtp")
    one_line_error(run_cli("render", tmp_path / "sphere.vtp", "-o", tmp_path / "x.png"),
                   "is a surface", "tetrahedralize")
    pyvista.Sphere().cast_to_unstructured_grid().save(tmp_path / "shell.vtu")
    one_line_error(run_cli("render", tmp_path / "shell.vtu", "-o", tmp_path / "x.png"),
                   "no 3D cells")


@needs_display
def test_render_reports_the_mappers_input_error(run_cli, tmp_path):
    """Tetrahedra that are all flat pass the cell-type check; the mapper's own error is shown."""
    import pyvista

    points = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]], float)
    flat = pyvista.UnstructuredGrid(np.array([4, 0, 1, 2, 3]), np.array([10], np.uint8), points)
    flat.point_data["s"] = np.arange(4.0)
    flat.save(tmp_path / "flat.vtu")
    one_line_error(run_cli("render", tmp_path / "flat.vtu", "-o", tmp_path / "x.png", "--quiet"),
                   "cannot render it", "non-zero volume")
    assert not (tmp_path / "x.png").exists()


@needs_display
@pytest.mark.parametrize("method", ["raycast", "projection"])
def test_render_shade(run_cli, post_path, tmp_path, method):
    """--shade lights the picture, the same with both mappers; --lights kit differs again."""
    from tetvolume.images import compare

    args = ("render", post_path, *SMALL, "--elevation", "-60", "--opacity", "sigmoid_8",
            "--quiet", "--method", method)
    ok(run_cli(*args, "-o", tmp_path / "plain.png"))
    ok(run_cli(*args, "-o", tmp_path / "head.png", "--shade", "--specular", "0.6"))
    ok(run_cli(*args, "-o", tmp_path / "kit.png", "--shade", "--specular", "0.6", "--lights",
               "kit"))
    assert compare(tmp_path / "plain.png", tmp_path / "head.png").max_error_8bit >= 30
    assert compare(tmp_path / "head.png", tmp_path / "kit.png").max_error_8bit >= 30
    if method == "projection":
        ok(run_cli(*args[:-1], "raycast", "-o", tmp_path / "rc.png", "--shade", "--specular",
                   "0.6"))
        assert compare(tmp_path / "head.png", tmp_path / "rc.png").max_error <= 2


def test_render_bad_options(run_cli, spx_path, tmp_path):
    one_line_error(run_cli("render", spx_path, "-o", tmp_path / "x.png", "--shade",
                           "--specular-power", "0"), "--specular-power 0", "1 to 128")
    one_line_error(run_cli("render", spx_path, "-o", tmp_path / "x.png", "--shade",
                           "--ambient", "2"), "--ambient", rc=2)
    one_line_error(run_cli("render", spx_path, "-o", tmp_path / "x.jpg"), "\\.png or \\.exr")
    one_line_error(run_cli("render", spx_path, "-o", tmp_path / "no" / "x.png"), "does not exist")
    one_line_error(run_cli("render", spx_path, "-o", tmp_path / "x.png", "--cmap", "nope"),
                   "--cmap nope", "colormap")
    one_line_error(run_cli("render", spx_path, "-o", tmp_path / "x.png", "--opacity", "nope"),
                   "--opacity nope", "sigmoid")
    one_line_error(run_cli("render", spx_path, "-o", tmp_path / "x.png", "--clim", "2", "1"),
                   "LO must not be above HI")


# ---------------------------------------------------------------------------
# tetrahedralize


def _check_tet_mesh(path):
    """All tets positive (numpy and vtkMeshQuality), boundary watertight; returns the grid."""
    import pyvista
    from vtkmodules.vtkFiltersCore import vtkFeatureEdges
    from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
    from vtkmodules.vtkFiltersVerdict import vtkMeshQuality

    from tetvolume.tetrahedralize import tet_signed_volumes

    grid = pyvista.read(path)
    assert grid.n_cells > 0
    assert set(np.unique(grid.celltypes)) == {pyvista.CellType.TETRA}
    assert tet_signed_volumes(grid).min() > 0.0
    q = vtkMeshQuality()
    q.SetInputData(grid)
    q.SetTetQualityMeasureToVolume()
    q.Update()
    volumes = pyvista.wrap(q.GetOutput()).cell_data["Quality"]
    assert volumes.min() > 0.0
    surface = vtkDataSetSurfaceFilter()
    surface.SetInputData(grid)
    edges = vtkFeatureEdges()
    edges.SetInputConnection(surface.GetOutputPort())
    edges.BoundaryEdgesOn()
    edges.NonManifoldEdgesOn()
    edges.FeatureEdgesOff()
    edges.ManifoldEdgesOff()
    edges.Update()
    assert edges.GetOutput().GetNumberOfCells() == 0
    return grid, volumes


@needs_display
def test_tetrahedralize_closed_sphere_and_render_it(run_cli, tmp_path):
    import pyvista

    pyvista.Sphere(theta_resolution=24, phi_resolution=24).save(tmp_path / "sphere.stl")
    out = ok(run_cli("tetrahedralize", tmp_path / "sphere.stl", "-o", tmp_path / "ball.vtu"))
    assert "tetrahedra:" in out and "field: distance" in out
    grid, _ = _check_tet_mesh(tmp_path / "ball.vtu")
    d = grid.point_data["distance"]
    assert grid.active_scalars_name == "distance"
    assert d.min() == pytest.approx(0.0, abs=1e-6) and 0.3 < d.max() <= 0.5
    # The mesh renders as it is.
    out = ok(run_cli("render", tmp_path / "ball.vtu", "-o", tmp_path / "ball.png", *SMALL,
                     "--quiet"))
    assert stat(out, "tets after tetrahedralization") == f"{grid.n_cells:,}"
    assert read_rgb(tmp_path / "ball.png").max() > 30


def test_tetrahedralize_options_and_formats(run_cli, tmp_path):
    import pyvista

    cube = pyvista.Cube().triangulate()
    cube.clear_data()
    cube.save(tmp_path / "cube.obj")
    ok(run_cli("tetrahedralize", tmp_path / "cube.obj", "-o", tmp_path / "cube.vtu",
               "--max-volume", "0.002", "--quality", "1.5", "--field", "gyroid", "--quiet"))
    grid, volumes = _check_tet_mesh(tmp_path / "cube.vtu")
    # TetGen's -a is a target: its mesh optimization after refinement may leave a few tets
    # somewhat larger (TetGen's own 'pq1.5a0.002' does the same).
    assert np.mean(volumes > 0.002) < 0.02 and volumes.max() < 1.5 * 0.002
    assert grid.n_cells >= 500  # 1 / 0.002
    assert volumes.sum() == pytest.approx(1.0, rel=1e-6)  # the unit cube, filled exactly
    assert grid.active_scalars_name == "gyroid"
    pyvista.Sphere().save(tmp_path / "sphere.ply")
    ok(run_cli("tetrahedralize", tmp_path / "sphere.ply", "-o", tmp_path / "s.vtk",
               "--field", "none", "--quiet"))
    grid, _ = _check_tet_mesh(tmp_path / "s.vtk")
    assert grid.n_arrays == 0


def test_tetrahedralize_python_api():
    import pyvista

    from tetvolume.tetrahedralize import FIELD_NAMES, tet_signed_volumes, tetrahedralize_surface

    sphere = pyvista.Sphere(theta_resolution=16, phi_resolution=16)
    for field in FIELD_NAMES:
        grid = tetrahedralize_surface(sphere, field=field)
        assert grid.active_scalars_name == field
        assert tet_signed_volumes(grid).min() > 0


def test_tetrahedralize_open_surface_fails(run_cli, tmp_path):
    import pyvista

    sphere = pyvista.Sphere(theta_resolution=24, phi_resolution=24)
    sphere.remove_cells(np.arange(12), inplace=True)
    sphere.save(tmp_path / "open.stl")
    one_line_error(run_cli("tetrahedralize", tmp_path / "open.stl", "-o", tmp_path / "o.vtu"),
                   "not closed", r"\d+ boundary edges")
    assert not (tmp_path / "o.vtu").exists()

    from tetvolume.errors import InputError
    from tetvolume.tetrahedralize import tetrahedralize_surface

    with pytest.raises(InputError, match="not closed"):
        tetrahedralize_surface(sphere)


def test_tetrahedralize_self_intersecting_fails(run_cli, tmp_path):
    import pyvista

    (pyvista.Sphere() + pyvista.Sphere(center=(0.3, 0.0, 0.0))).save(tmp_path / "two.ply")
    one_line_error(run_cli("tetrahedralize", tmp_path / "two.ply", "-o", tmp_path / "o.vtu"),
                   "TetGen could not tetrahedralize", "intersects itself")


def test_tetrahedralize_errors(run_cli, tmp_path):
    import pyvista

    one_line_error(run_cli("tetrahedralize", tmp_path / "none.stl", "-o", tmp_path / "o.vtu"),
                   "no such file")
    (tmp_path / "junk.stl").write_bytes(b"solid junk\nnot really\n")
    one_line_error(run_cli("tetrahedralize", tmp_path / "junk.stl", "-o", tmp_path / "o.vtu"),
                   "junk.stl")
    pyvista.Sphere().save(tmp_path / "s.stl")
    one_line_error(run_cli("tetrahedralize", tmp_path / "s.stl", "-o", tmp_path / "o.vtu",
                           "--field", "nope"), "unknown field 'nope'")
    one_line_error(run_cli("tetrahedralize", tmp_path / "s.stl", "-o", tmp_path / "o.vtu",
                           "--quality", "0.9"), "above 1.0")
    one_line_error(run_cli("tetrahedralize", tmp_path / "s.stl", "-o", tmp_path / "o.png"),
                   "\\.vtu or \\.vtk")
    # A texture index past the end would crash VTK 9.1's OBJ reader: refused first.
    (tmp_path / "bad.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/3\n")
    one_line_error(run_cli("tetrahedralize", tmp_path / "bad.obj", "-o", tmp_path / "o.vtu"),
                   "malformed OBJ")


# ---------------------------------------------------------------------------
# compare


def test_compare(run_cli, tmp_path):
    from tetvolume.images import compare, read_image, write_image

    rng = np.random.default_rng(7)
    a = (rng.random((40, 50, 3)) * 255).astype(np.uint8)
    b = a.copy()
    b[10:20, 10:20] = 255 - b[10:20, 10:20]
    write_image(tmp_path / "a.png", a)
    write_image(tmp_path / "b.png", b)
    out = ok(run_cli("compare", tmp_path / "a.png", tmp_path / "b.png", "--diff",
                     tmp_path / "d.png"))
    expected = compare(a, b)
    assert float(stat(out, "PSNR").split()[0]) == pytest.approx(expected.psnr, abs=0.01)
    assert float(stat(out, "RMSE")) == pytest.approx(expected.rmse, abs=1e-6)
    assert float(stat(out, "max error").split()[0]) == pytest.approx(expected.max_error, abs=1e-6)
    d = read_image(tmp_path / "d.png")
    assert d.shape == (40, 50, 3)
    assert d[:10].max() == 0.0 and d[10:20, 10:20].max() > 0.9
    out = ok(run_cli("compare", tmp_path / "a.png", tmp_path / "a.png", "--min-psnr", "40"))
    assert stat(out, "PSNR") == "inf dB"
    one_line_error(run_cli("compare", tmp_path / "a.png", tmp_path / "b.png", "--min-psnr", "60"),
                   "below 60 dB")


def test_compare_errors(run_cli, tmp_path):
    from tetvolume.images import write_image

    write_image(tmp_path / "a.png", np.zeros((8, 8, 3), np.uint8))
    write_image(tmp_path / "small.png", np.zeros((4, 8, 3), np.uint8))
    one_line_error(run_cli("compare", tmp_path / "a.png", tmp_path / "small.png"),
                   "differ in size", "8x8 and 8x4")
    one_line_error(run_cli("compare", tmp_path / "a.png", tmp_path / "none.png"), "no such file")
    (tmp_path / "junk.png").write_bytes(b"not a png")
    one_line_error(run_cli("compare", tmp_path / "a.png", tmp_path / "junk.png"),
                   "cannot read it as an image")


# ---------------------------------------------------------------------------
# demo


@needs_display
def test_demo(run_cli, data_dir, tmp_path):
    from tetvolume.images import compare

    out_dir = tmp_path / "out"
    out = ok(run_cli("demo", "--data", data_dir, "--out", out_dir, "--size", "128", "128",
                     "--quiet"))
    for name in ["lox-raycast.png", "lox-projection.png", "lox-vtk-pt.png",
                 "lox-side-by-side.png"]:
        assert (out_dir / name).exists(), name
    for label in ("vtkGPUTetraRayCastMapper", "vtkGPUCellProjectionMapper",
                  "VTK vtkProjectedTetrahedraMapper"):
        line = next(line for line in out.splitlines() if line.startswith(label + ":"))
        assert re.search(r"time to first frame \d+ ms, following frame \d+ ms", line), line
    raycast = read_rgb(out_dir / "lox-raycast.png")
    assert raycast.shape == (128, 128, 3) and raycast.max() > 50
    side = read_rgb(out_dir / "lox-side-by-side.png")
    assert side.shape[1] >= 3 * 128
    assert compare(out_dir / "lox-projection.png", out_dir / "lox-raycast.png").psnr >= 35.0
    one_line_error(run_cli("demo", "--data", tmp_path / "nodata", "--out", out_dir),
                   "postxyz.bin: no such file")


# ---------------------------------------------------------------------------
# bench


def test_bench_subcommand(run_cli, monkeypatch, capsys):
    from tetvolume import cli

    ok(run_cli("bench", "--help"))
    # The arguments go through untouched, and the bench's status comes back.
    seen = []
    fake = types.ModuleType("tetvolume.bench")
    fake.main = lambda argv: seen.append(argv) or 3
    monkeypatch.setitem(sys.modules, "tetvolume.bench", fake)
    assert cli.main(["bench", "--data", "Data", "--out", "x", "-v", "--help"]) == 3
    assert seen == [["--data", "Data", "--out", "x", "-v", "--help"]]
    fake.main = lambda argv: sys.exit(0)
    assert cli.main(["bench"]) == 0


def test_internal_errors_are_one_line(monkeypatch, capsys):
    from tetvolume import cli

    def boom(args):
        raise RuntimeError("something\nbroke")

    monkeypatch.setattr(cli, "_cmd_compare", boom)
    monkeypatch.delenv("TETVOLUME_DEBUG", raising=False)
    assert cli.main(["compare", "a.png", "b.png"]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "internal error: RuntimeError: something broke" in err


# ---------------------------------------------------------------------------
# without an X display (vtkTetHeadlessRenderWindow through EGL): these unset
# DISPLAY themselves, so the run under Xvfb covers them too

NO_DISPLAY = {"DISPLAY": None, "TETVOLUME_HEADLESS": None}


@needs_opengl
def test_render_without_display(run_cli, spx_path, tmp_path, check_baseline):
    out_png = tmp_path / "spx.png"
    r = run_cli("render", spx_path, "-o", out_png, *SMALL, "--azimuth", "30", "--elevation", "20",
                "--zoom", "1.3", "--cmap", "viridis", "--opacity", "linear", "--quiet",
                env=NO_DISPLAY)
    ok(r)
    assert r.stderr == "", r.stderr
    check_baseline(read_rgb(out_png), "python_cli_render_spx.png")


@needs_opengl
def test_demo_without_display(run_cli, data_dir, tmp_path):
    r = run_cli("demo", "--data", data_dir, "--out", tmp_path, "--size", "64", "64", "--quiet",
                env=NO_DISPLAY)
    ok(r)
    assert r.stderr == "", r.stderr
    assert read_rgb(tmp_path / "lox-raycast.png").max() > 50


def test_add_volume_without_display(tmp_path, spx_path, check_baseline):
    """The pyvista helper on an off-screen plotter, in a process without DISPLAY."""
    script = tmp_path / "add_volume.py"
    script.write_text(
        "import sys, pyvista, tetvolume\n"
        "pl = pyvista.Plotter(off_screen=True, window_size=(200, 200))\n"
        "pl.background_color = 'black'\n"
        "pl.disable_anti_aliasing()\n"
        "tetvolume.add_volume(pl, pyvista.read(sys.argv[1]), cmap='viridis', opacity='linear',\n"
        "                     clim=(0.0, 1.5), show_scalar_bar=False)\n"
        "pl.view_vector((1.0, -0.8, 0.5), viewup=(0.0, 0.0, 1.0))\n"
        "pl.screenshot(sys.argv[2])\n"
        "print(type(pl.ren_win).__name__, pl.ren_win.GetActivePlatformName())\n")
    out_png = tmp_path / "spx.png"
    r = subprocess.run([sys.executable, str(script), str(spx_path), str(out_png)],
                       capture_output=True, text=True, timeout=300, env=environment(**NO_DISPLAY))
    assert r.returncode == 0, r.stderr
    if headless_problem():
        pytest.skip(f"no headless OpenGL here: {headless_problem()}")
    assert r.stdout.split()[:2] == ["vtkTetHeadlessRenderWindow", "EGL"], r.stdout
    check_baseline(read_rgb(out_png), "python_add_volume_raycast_spx.png")


def test_no_opengl_says_what_to_install(run_cli, spx_path, tmp_path):
    """OSMesa asked for without its preload cannot work: one line, no picture, what to do."""
    r = run_cli("render", spx_path, "-o", tmp_path / "x.png", *SMALL,
                env={"DISPLAY": None, "TETVOLUME_HEADLESS": "osmesa", "LD_PRELOAD": None})
    line = one_line_error(r, "no OpenGL without an X display", "OSMesa", "install")
    assert "apt-get install" in line
    assert not (tmp_path / "x.png").exists()


def test_one_matplotlib():
    """Debian's matplotlib alone: no "multiple versions of Matplotlib" warning anywhere."""
    r = subprocess.run([sys.executable, "-W", "error", "-c",
                        "import matplotlib.pyplot, pyvista; "
                        "from mpl_toolkits.mplot3d import Axes3D"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and r.stderr == "", r.stderr


@pytest.mark.parametrize("args", [["--help"], ["demo", "--help"], ["compare", "--help"]])
def test_cli_says_nothing_on_stderr(run_cli, args):
    r = run_cli(*args, env=NO_DISPLAY)
    assert r.returncode == 0 and r.stderr == "", r.stderr
