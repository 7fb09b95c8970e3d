"""The package: imports, the wrapped classes, readers, transfer functions, image comparison."""

import math

import numpy as np
import pytest
import vtkmodules.vtkRenderingVolume as vtk_volume


def test_import_gives_wrapped_classes_and_python_layer():
    import tetvolume

    for name in ("vtkGPUTetraRayCastMapper", "vtkTetVolumeMapper", "vtkTetMesh",
                 "vtkTetTransferFunction", "vtkTetPreIntegrationTable"):
        assert hasattr(tetvolume, name), name
    assert callable(tetvolume.add_volume)
    assert tetvolume.__version__
    # The pure-Python submodules load on first use.
    for name in ("cli", "images", "readers", "render", "tetrahedralize", "transfer", "demo"):
        assert getattr(tetvolume, name).__name__ == f"tetvolume.{name}"
    with pytest.raises(AttributeError):
        tetvolume.no_such_thing  # noqa: B018


def test_raycast_mapper_is_an_unstructured_grid_volume_mapper():
    import tetvolume

    assert issubclass(tetvolume.vtkGPUTetraRayCastMapper, vtk_volume.vtkUnstructuredGridVolumeMapper)
    assert issubclass(tetvolume.vtkGPUTetraRayCastMapper, tetvolume.vtkTetVolumeMapper)
    m = tetvolume.vtkGPUTetraRayCastMapper()
    assert isinstance(m, vtk_volume.vtkUnstructuredGridVolumeMapper)
    assert m.GetGPUBytesPerTet() == 0.0  # nothing uploaded before a render
    assert m.GetLastInputError() == ""


def test_projection_mapper_is_an_unstructured_grid_volume_mapper():
    import tetvolume

    cls = tetvolume.vtkGPUCellProjectionMapper
    assert issubclass(cls, vtk_volume.vtkUnstructuredGridVolumeMapper)
    assert issubclass(cls, tetvolume.vtkTetVolumeMapper)


# ---------------------------------------------------------------------------
# readers


def test_read_legacy_and_select_scalars(spx_path, post_path):
    from tetvolume import readers

    spx = readers.read_dataset(spx_path)
    assert (spx.GetNumberOfPoints(), spx.GetNumberOfCells()) == (2896, 12936)
    assert readers.select_scalars(spx) == ("point", "scalars")
    post = readers.read_dataset(post_path)
    assert post.GetNumberOfCells() == 8750
    # post.vtk has no active scalars: the first point array is taken.
    assert readers.select_scalars(post) == ("point", "Pressure")
    assert readers.select_scalars(post, "Pressure") == ("point", "Pressure")
    with pytest.raises(readers.InputError, match="no array named 'nope'.*Pressure"):
        readers.select_scalars(post, "nope")


def test_read_plot3d_block0_with_function(data_dir):
    from tetvolume import readers

    d = readers.read_dataset(data_dir / "blunt-fin" / "bluntfinxyz.bin",
                             data_dir / "blunt-fin" / "bluntfinq.bin", function=100)
    assert d.GetClassName() == "vtkStructuredGrid"
    assert d.GetNumberOfPoints() == 40960
    assert readers.select_scalars(d) == ("point", "Density")
    v = readers.read_dataset(data_dir / "lox-post" / "postxyz.bin",
                             data_dir / "lox-post" / "postq.bin")  # default 153
    assert v.GetNumberOfPoints() == 109744
    assert readers.select_scalars(v) == ("point", "VelocityMagnitude")
    with pytest.raises(readers.InputError, match="function 999"):
        readers.read_dataset(data_dir / "lox-post" / "postxyz.bin",
                             data_dir / "lox-post" / "postq.bin", function=999)
    with pytest.raises(readers.InputError, match="solution"):
        readers.read_dataset(data_dir / "lox-post" / "postxyz.bin")


def write_two_block_exodus(post_path, path):
    """post.vtk cut into two element blocks, written with vtkExodusIIWriter."""
    from vtkmodules.vtkCommonCore import vtkIdList
    from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet
    from vtkmodules.vtkFiltersExtraction import vtkExtractCells
    from vtkmodules.vtkIOExodus import vtkExodusIIWriter

    from tetvolume import readers

    grid = readers.read_dataset(post_path)
    n = grid.GetNumberOfCells()
    blocks = vtkMultiBlockDataSet()
    for b, (lo, hi) in enumerate(((0, n // 2), (n // 2, n))):
        ids = vtkIdList()
        for i in range(lo, hi):
            ids.InsertNextId(i)
        ex = vtkExtractCells()
        ex.SetInputData(grid)
        ex.SetCellList(ids)
        ex.Update()
        blocks.SetBlock(b, ex.GetOutput())
    w = vtkExodusIIWriter()
    w.SetFileName(str(path))
    w.SetInputData(blocks)
    w.WriteAllTimeStepsOff()
    assert w.Write() == 1
    return path


def test_read_exodus_merges_blocks(post_path, tmp_path):
    from vtkmodules.vtkIOExodus import vtkExodusIIReader

    from tetvolume import readers

    path = write_two_block_exodus(post_path, tmp_path / "post.exo")
    r = vtkExodusIIReader()
    r.SetFileName(str(path))
    r.UpdateInformation()
    assert r.GetNumberOfObjects(vtkExodusIIReader.ELEM_BLOCK) == 2
    d = readers.read_dataset(path)
    assert d.GetClassName() == "vtkUnstructuredGrid"
    assert d.GetNumberOfCells() == 8750
    assert "Pressure" in readers.array_names(d)["point"]


@pytest.mark.parametrize("content, suffix, message", [
    (None, ".vtk", "no such file"),
    (b"# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 3 float\n1 2\n",
     ".vtk", "cannot read it as a legacy VTK file"),
    (b"not a vtk file at all\n", ".vtk", "cannot read it as a legacy VTK file"),
    (bytes(range(256)) * 4, ".vtu", "cannot read it as a VTK XML file"),
    (bytes(range(256)) * 4, ".exo", "cannot read it as an Exodus II file"),
    (b"CDF\x01garbage-garbage", ".e", "cannot read it as an Exodus II file"),
    (b"hello", ".xyz123", "unknown format"),
    (b"", ".vtk", "is empty"),
])
def test_reader_errors(tmp_path, content, suffix, message, capfd):
    from tetvolume import readers

    path = tmp_path / f"input{suffix}"
    if content is not None:
        path.write_bytes(content)
    with pytest.raises(readers.InputError, match=message):
        readers.read_dataset(path)
    # Nothing leaks to the terminal (VTK's and the Exodus library's own messages are caught).
    out, err = capfd.readouterr()
    assert err == ""


def test_check_volumetric():
    import pyvista

    from tetvolume import readers

    with pytest.raises(readers.InputError, match="surface"):
        readers.check_volumetric(pyvista.Sphere())
    with pytest.raises(readers.InputError, match="no 3D cells"):
        readers.check_volumetric(pyvista.Sphere().cast_to_unstructured_grid())
    readers.check_volumetric(pyvista.ImageData(dimensions=(3, 3, 3)))


# ---------------------------------------------------------------------------
# transfer functions


def test_default_opacity_unit_distance(spx_path):
    import pyvista

    from tetvolume.transfer import default_opacity_unit_distance

    mesh = pyvista.read(spx_path)
    expected = mesh.length / (np.cbrt(mesh.n_points) - 1)
    assert default_opacity_unit_distance(mesh) == pytest.approx(expected)
    # Scale invariant: the same mesh in millimetres has a 1000 times larger unit.
    scaled = mesh.scale(1000.0, inplace=False)
    assert default_opacity_unit_distance(scaled) == pytest.approx(1000 * expected)


@pytest.mark.parametrize("opacity", ["linear", "linear_r", "geom", "geom_r", "sigmoid_5",
                                     "sigmoid_10_r", "foreground"])
def test_opacity_presets_are_pyvistas(opacity):
    import pyvista

    from tetvolume.transfer import make_lookup_table

    lut = make_lookup_table(cmap="viridis", opacity=opacity, clim=(0.0, 1.0), n_colors=256)
    expected = pyvista.opacity_transfer_function(opacity, 256)
    assert np.array_equal(np.asarray(lut.values)[:, 3], expected)


def test_unknown_opacity_and_cmap():
    from tetvolume import transfer
    from tetvolume.errors import InputError

    with pytest.raises(ValueError, match="Opacity transfer function"):
        transfer.make_lookup_table(cmap="viridis", opacity="nope", clim=(0, 1))
    with pytest.raises(InputError, match="not a matplotlib colormap"):
        transfer.check_cmap("no_such_colormap")
    assert transfer.parse_opacity("0.5") == 0.5
    assert transfer.parse_opacity("0,0.5,1") == [0.0, 0.5, 1.0]
    assert transfer.parse_opacity("sigmoid_3") == "sigmoid_3"
    assert transfer.resolve_clim(2.0, None) == (-2.0, 2.0)
    assert transfer.resolve_clim(None, np.array([np.nan, 1.0, 3.0])) == (1.0, 3.0)


# ---------------------------------------------------------------------------
# image comparison


def test_compare_identical_and_known_errors():
    from tetvolume.images import compare, difference_image

    a = np.zeros((20, 30, 3), np.float32)
    r = compare(a, a)
    assert math.isinf(r.psnr) and r.rmse == 0.0 and r.max_error == 0.0
    b = a + 0.1
    r = compare(a, b)
    assert r.rmse == pytest.approx(0.1, rel=1e-5)
    assert r.psnr == pytest.approx(20.0, abs=1e-3)  # 20 log10(1 / 0.1)
    assert r.max_error == pytest.approx(0.1, rel=1e-5)
    c = a.copy()
    c[5, 7, 1] = 1.0  # one channel of one pixel fully off
    r = compare(a, c)
    assert r.max_error == pytest.approx(1.0)
    assert r.max_pixel == (7, 5)
    assert r.rmse == pytest.approx(math.sqrt(1.0 / a.size), rel=1e-4)
    d = difference_image(a, c).get_pixels()
    assert d.shape == (20, 30, 3) and d[5, 7, 1] == pytest.approx(1.0) and d.sum() == pytest.approx(1.0)
    # uint8 images are scaled by 1/255.
    u = np.zeros((4, 4, 3), np.uint8)
    v = u.copy()
    v[...] = 51
    assert compare(u, v).max_error == pytest.approx(0.2, abs=1e-6)


def test_compare_files_and_errors(tmp_path):
    from tetvolume.errors import InputError
    from tetvolume.images import compare, read_image, write_image

    img = (np.random.default_rng(1).random((16, 16, 3)) * 255).astype(np.uint8)
    write_image(tmp_path / "a.png", img)
    assert np.array_equal((read_image(tmp_path / "a.png") * 255 + 0.5).astype(np.uint8), img)
    assert compare(tmp_path / "a.png", img).psnr > 100.0  # equal up to float rounding
    with pytest.raises(InputError, match="differ in size"):
        compare(img, img[:8])
    with pytest.raises(InputError, match="no such file"):
        compare(tmp_path / "missing.png", img)
    (tmp_path / "junk.png").write_bytes(b"junk")
    with pytest.raises(InputError, match="cannot read it as an image"):
        compare(tmp_path / "junk.png", img)


def test_exr_roundtrip_is_float_premultiplied(tmp_path):
    import OpenImageIO as oiio

    from tetvolume.images import read_image, write_image

    rgba = np.zeros((8, 8, 4), np.float32)
    rgba[..., 3] = np.linspace(0, 1, 8)[None, :]
    rgba[..., 0] = 0.5 * rgba[..., 3]
    write_image(tmp_path / "x.exr", rgba)
    buf = oiio.ImageBuf(str(tmp_path / "x.exr"))
    spec = buf.spec()
    assert spec.format == oiio.FLOAT
    assert tuple(spec.channelnames) == ("R", "G", "B", "A")
    assert spec.alpha_channel == 3
    assert np.allclose(read_image(tmp_path / "x.exr"), rgba)
