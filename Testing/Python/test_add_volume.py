"""tetvolume.add_volume: the pyvista way, on real data, against baselines and the exact reference.

The plotters keep pyvista's default anti-aliasing (8x MSAA asked for; Mesa
gives 4x): both mappers draw the same picture into it as into a plain window.
"""

import numpy as np
import pytest
from conftest import needs_display
from vtkmodules.vtkRenderingCore import (VTK_SCALAR_MODE_USE_CELL_DATA,
                                         VTK_SCALAR_MODE_USE_POINT_DATA)

SIZE = (200, 200)


def _plotter(**kwargs):
    import pyvista

    pl = pyvista.Plotter(off_screen=True, window_size=SIZE, **kwargs)
    pl.background_color = "black"
    return pl


def exact_picture(pl, actor):
    """The volume as vtkTetVolumeReference draws it for this camera, over the background.

    Same input, scalars, volume property, matrix, blend mode, opacity
    convention, clipping planes and lights (shading) as the actor's mapper: the picture
    pyvista's parameters ask
    for, integrated exactly.  An (h, w, 3) uint8 array, top row first.
    """
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonDataModel import vtkImageData

    import tetvolume

    mapper = actor.mapper
    ref = tetvolume.vtkTetVolumeReference()
    ref.SetInputData(mapper.GetInputDataObject(0, 0))
    ref.SetScalarMode(mapper.GetScalarMode())
    if mapper.GetArrayName():
        ref.SetScalarArrayName(mapper.GetArrayName())
    ref.SetProperty(actor.GetProperty())
    pl.renderer.ResetCameraClippingRange()
    ref.SetCamera(pl.camera)
    ref.SetVolumeMatrix(actor.GetMatrix())
    ref.SetSize(*SIZE)
    ref.SetOpacityConvention(mapper.GetOpacityConvention())
    ref.SetBlendMode(mapper.GetBlendMode())
    ref.SetClippingPlanes(mapper.GetClippingPlanes())
    ref.SetLights(pl.renderer.GetLights())
    ref.SetTwoSidedLighting(pl.renderer.GetTwoSidedLighting())
    assert ref.Render()
    rgb = vtkImageData()
    tetvolume.vtkTetVolumeReference.CompositeOverBackground(
        ref.GetOutput(), list(pl.background_color.float_rgb), rgb)
    return vtk_to_numpy(rgb.GetPointData().GetScalars()).reshape(SIZE[1], SIZE[0], 3)[::-1]


def assert_exact(img, pl, actor, max_error=2):
    """Our screenshot (no scalar bar or other props in it) against exact_picture."""
    ref = exact_picture(pl, actor).astype(int)
    diff = np.abs(img.astype(int) - ref)
    assert ref.max() > 50  # something to compare
    assert diff.max() <= max_error, f"{(diff.max(axis=2) > max_error).sum()} pixels off, " \
                                    f"up to {diff.max()}/255"


def _shoot(pl, view):
    """Look along view = (direction, zoom) at the whole mesh, z up; the screenshot."""
    direction, zoom = view
    pl.view_vector(direction, viewup=(0.0, 0.0, 1.0))
    pl.camera.zoom(zoom)
    return pl.screenshot(return_img=True)


# Oblique views, each fitted to its mesh.
SPX_VIEW = ((1.0, -0.8, 0.5), 1.0)
POST_VIEW = ((0.5, -0.8, 0.9), 1.2)
BLUNTFIN_VIEW = ((0.5, -1.0, 0.6), 1.4)


@pytest.fixture
def spx(spx_path):
    import pyvista

    return pyvista.read(spx_path)


@pytest.fixture
def post(post_path):
    import pyvista

    return pyvista.read(post_path)


def _rendered_ok(actor, n_tets):
    mapper = actor.mapper
    assert mapper.GetLastInputError() == ""
    assert mapper.GetMesh().GetNumberOfTets() == n_tets
    assert mapper.GetLastPasses() >= 1
    assert mapper.GetGPUBytesPerTet() > 0


@needs_display
def test_raycast_spx_baseline(spx, check_baseline):
    import tetvolume

    pl = _plotter()
    actor = tetvolume.add_volume(pl, spx, cmap="viridis", opacity="linear", clim=(0.0, 1.5),
                                 show_scalar_bar=False)
    img = _shoot(pl, SPX_VIEW)
    _rendered_ok(actor, 12936)
    assert img.shape == (SIZE[1], SIZE[0], 3) and img.max() > 50
    check_baseline(img, "python_add_volume_raycast_spx.png")
    pl.close()


@needs_display
def test_projection_spx_baseline_and_agrees_with_raycast(spx, check_baseline):
    import tetvolume
    from tetvolume.images import compare

    if getattr(tetvolume, "vtkGPUCellProjectionMapper", None) is None:
        pytest.skip("tetvolume.vtkGPUCellProjectionMapper is not in this build yet")
    images = {}
    for method in ("projection", "raycast"):
        pl = _plotter()
        actor = tetvolume.add_volume(pl, spx, method=method, cmap="viridis", opacity="linear",
                                     clim=(0.0, 1.5), show_scalar_bar=False)
        images[method] = _shoot(pl, SPX_VIEW)
        _rendered_ok(actor, 12936)
        assert isinstance(actor.mapper, tetvolume.vtkGPUCellProjectionMapper
                          if method == "projection" else tetvolume.vtkGPUTetraRayCastMapper)
        pl.close()
    check_baseline(images["projection"], "python_add_volume_projection_spx.png")
    # Both integrate the same transfer function exactly; SPX is strongly non-convex.
    assert compare(images["projection"], images["raycast"]).psnr >= 40.0


@needs_display
def test_maximum_intensity_post_with_presets_baseline(post, check_baseline):
    import tetvolume

    pl = _plotter()
    actor = tetvolume.add_volume(pl, post, scalars="Pressure", cmap="coolwarm",
                                 opacity="sigmoid_5", blending="maximum", show_scalar_bar=False)
    assert actor.mapper.GetBlendMode() == actor.mapper.MAXIMUM_INTENSITY_BLEND
    img = _shoot(pl, POST_VIEW)
    _rendered_ok(actor, 8750)
    check_baseline(img, "python_add_volume_maximum_post.png")
    pl.close()


@needs_display
def test_structured_grid_is_tetrahedralized_as_pyvista_does(data_dir, check_baseline):
    """A PLOT3D structured grid straight from VTK (not pyvista), split as pyvista splits it."""
    import tetvolume
    from tetvolume import readers

    grid = readers.read_dataset(data_dir / "blunt-fin" / "bluntfinxyz.bin",
                                data_dir / "blunt-fin" / "bluntfinq.bin", function=100)
    assert grid.GetClassName() == "vtkStructuredGrid"
    pl = _plotter()
    # The unit distance the baseline was made with (about one cell; pyvista's default is 1.0).
    actor = tetvolume.add_volume(pl, grid, cmap="plasma", opacity="sigmoid_5", clim=(0.2, 3.0),
                                 opacity_unit_distance=0.7281, show_scalar_bar=False)
    img = _shoot(pl, BLUNTFIN_VIEW)
    # pyvista casts the 37479 hexahedra to an unstructured grid and triangulates
    # it (6 tets each, 224874); the mapper drops the 116 of zero volume.
    assert actor.mapper.GetInputDataObject(0, 0).GetNumberOfCells() == 224874
    _rendered_ok(actor, 224874 - 116)
    check_baseline(img, "python_add_volume_bluntfin.png")
    pl.close()


@needs_display
def test_cell_scalars_as_pyvista(spx):
    """pyvista averages a mesh's cell data to the points; a cell-sized array stays per cell."""
    import tetvolume

    cells = spx.point_data_to_cell_data()
    pl = _plotter()
    actor = tetvolume.add_volume(pl, cells, scalars="scalars", show_scalar_bar=False)
    assert actor.mapper.GetScalarMode() == VTK_SCALAR_MODE_USE_POINT_DATA
    _shoot(pl, SPX_VIEW)
    _rendered_ok(actor, 12936)
    pl.close()

    pl = _plotter()
    values = np.asarray(cells.cell_data["scalars"])
    actor = tetvolume.add_volume(pl, spx, scalars=values * 2.0, opacity_unit_distance=3.0,
                                 show_scalar_bar=False)
    assert actor.mapper.GetScalarMode() == VTK_SCALAR_MODE_USE_CELL_DATA
    img = _shoot(pl, SPX_VIEW)
    _rendered_ok(actor, 12936)
    assert "Data" not in spx.point_data and "Data" not in spx.cell_data  # caller's mesh as it was
    assert actor.mapper.scalar_range == pytest.approx((values.min() * 2.0, values.max() * 2.0))
    assert_exact(img, pl, actor)
    pl.close()


@needs_display
def test_image_data_input_uses_the_gpu_ray_cast_convention():
    """ImageData: pyvista would use vtkSmartVolumeMapper, so its opacity convention."""
    import pyvista

    import tetvolume

    image = pyvista.ImageData(dimensions=(7, 7, 7), spacing=(0.5, 0.5, 0.5))
    image.point_data["r"] = np.linalg.norm(image.points - image.center, axis=1)
    pl = _plotter()
    actor = tetvolume.add_volume(pl, image, cmap="inferno", opacity="linear_r",
                                 show_scalar_bar=False)
    assert actor.mapper.GetOpacityConvention() == actor.mapper.GPU_RAY_CAST_OPACITY
    assert actor.prop.GetScalarOpacityUnitDistance() == pytest.approx(image.length / 6.0)
    img = _shoot(pl, ((1.0, 1.0, 1.0), 1.0))
    assert actor.mapper.GetLastInputError() == ""
    assert actor.mapper.GetMesh().GetNumberOfTets() == 5 * 6 ** 3
    assert_exact(img, pl, actor)
    pl.close()


@needs_display
def test_scalar_bar_like_pyvista(spx):
    import tetvolume

    pl = _plotter()
    tetvolume.add_volume(pl, spx)
    assert list(pl.scalar_bars.keys()) == ["scalars"]
    pl.close()
    pl = _plotter()
    tetvolume.add_volume(pl, spx, scalars="scalars", show_scalar_bar=False)
    assert len(pl.scalar_bars) == 0
    pl.close()


def test_returns_a_volume_in_the_renderer(spx):
    import tetvolume
    from vtkmodules.vtkRenderingCore import vtkVolume

    pl = _plotter()
    actor = tetvolume.add_volume(pl, spx, show_scalar_bar=False)
    assert isinstance(actor, vtkVolume)
    assert isinstance(actor.mapper, tetvolume.vtkGPUTetraRayCastMapper)
    assert pl.renderer.GetVolumes().IsItemPresent(actor)
    assert pl.renderer.GetVolumes().GetNumberOfItems() == 1
    assert pl.mapper is actor.mapper
    pl.close()


def test_unit_distance_and_convention_default_to_pyvistas(spx):
    import tetvolume

    pl = _plotter()
    a = tetvolume.add_volume(pl, spx, show_scalar_bar=False)
    assert a.prop.GetScalarOpacityUnitDistance() == 1.0  # VTK's, as pyvista leaves it for meshes
    assert a.mapper.GetOpacityConvention() == a.mapper.UNSTRUCTURED_GRID_OPACITY
    b = tetvolume.add_volume(pl, spx, opacity_unit_distance=0.25, show_scalar_bar=False)
    assert b.prop.GetScalarOpacityUnitDistance() == pytest.approx(0.25)
    pl.close()


@needs_display
@pytest.mark.parametrize("method", ["raycast", "projection"])
def test_multisampling_is_kept_and_changes_nothing(spx, method):
    """pyvista's default MSAA stays on, unwarned, and the volume's picture is the plain one."""
    import warnings

    import tetvolume

    if method == "projection" and getattr(tetvolume, "vtkGPUCellProjectionMapper", None) is None:
        pytest.skip("tetvolume.vtkGPUCellProjectionMapper is not in this build yet")
    images = {}
    for msaa in (True, False):
        pl = _plotter()
        if not msaa:
            pl.disable_anti_aliasing()
        samples = pl.render_window.GetMultiSamples()
        with warnings.catch_warnings(record=True) as record:
            warnings.simplefilter("always")
            actor = tetvolume.add_volume(pl, spx, method=method, cmap="viridis", clim=(0.0, 1.5),
                                         opacity_unit_distance=0.5, show_scalar_bar=False)
        assert [str(w.message) for w in record if "tetvolume" in str(w.message)] == []
        assert pl.render_window.GetMultiSamples() == samples
        images[msaa] = _shoot(pl, SPX_VIEW)
        _rendered_ok(actor, 12936)
        if msaa:
            assert pl.render_window.GetMultiSamples() > 1  # Mesa's llvmpipe: 4 of the 8 asked
            framebuffer = pl.render_window.GetRenderFramebuffer()
            assert framebuffer is not None and framebuffer.GetMultiSamples() > 1
        pl.close()
    assert images[True].max() > 50
    assert np.array_equal(images[True], images[False])


@needs_display
def test_msaa_scene_with_pyvista_props_baseline(spx, check_baseline):
    """Our volume among pyvista's surfaces, labels and bounds, with pyvista's default MSAA."""
    import pyvista

    import tetvolume

    pl = _plotter()
    assert pl.render_window.GetMultiSamples() > 1
    tetvolume.add_volume(pl, spx, cmap="cool", opacity="linear", clim=(0.0, 2.0),
                         opacity_unit_distance=0.3, show_scalar_bar=False)
    pl.add_mesh(pyvista.Sphere(radius=1.2, center=(0.0, 0.0, 0.0)), color="orange")
    pl.add_mesh(pyvista.Line((-3.0, -3.5, -4.7), (3.0, 3.5, 4.7)), color="white", line_width=3)
    pl.add_point_labels(np.array([[0.0, 0.0, 4.7]]), ["top"], font_size=12, point_size=6,
                        text_color="white", shape=None)
    pl.show_bounds(color="white", font_size=8)
    img = _shoot(pl, (SPX_VIEW[0], 0.85))
    assert pl.render_window.GetMultiSamples() > 1
    check_baseline(img, "python_add_volume_msaa_scene.png")
    pl.close()


@needs_display
def test_scalar_bar_args_baseline(post, check_baseline):
    import tetvolume

    pl = _plotter()
    args = dict(title="Pressure", vertical=True, n_labels=3, color="white", title_font_size=14,
                label_font_size=12, position_x=0.72, position_y=0.1, width=0.12, height=0.75,
                fmt="%.1f")
    actor = tetvolume.add_volume(pl, post, scalars="Pressure", cmap="plasma", opacity="linear",
                                 opacity_unit_distance=2.0, scalar_bar_args=args)
    bar = pl.scalar_bars["Pressure"]
    assert bar.GetNumberOfLabels() == 3 and bar.GetOrientation() == 1
    img = _shoot(pl, POST_VIEW)
    check_baseline(img, "python_add_volume_scalar_bar_args.png")
    pl.remove_scalar_bar()
    assert_exact(pl.screenshot(return_img=True), pl, actor)
    pl.close()


@needs_display
def test_log_scale_baseline(spx, check_baseline):
    """Scalars over two decades: log_scale spreads the colormap over them."""
    import tetvolume

    values = 10.0 ** np.asarray(spx["scalars"], dtype=float)
    pl = _plotter()
    bar = dict(title="10^s", color="white", vertical=True, n_labels=3, fmt="%.0f",
               position_x=0.78, width=0.1)
    actor = tetvolume.add_volume(pl, spx, scalars=values, log_scale=True, cmap="viridis",
                                 opacity=0.3, scalar_bar_args=bar)
    assert actor.mapper.lookup_table.log_scale
    img = _shoot(pl, SPX_VIEW)
    check_baseline(img, "python_add_volume_log_scale.png")
    pl.remove_scalar_bar()
    log = pl.screenshot(return_img=True)
    assert_exact(log, pl, actor)
    pl.close()
    pl = _plotter()
    linear = tetvolume.add_volume(pl, spx, scalars=values, cmap="viridis", opacity=0.3,
                                  show_scalar_bar=False)
    diff = np.abs(_shoot(pl, SPX_VIEW).astype(int) - log).max(axis=2)
    assert (diff > 10).sum() > 3000  # the log scale shows: 6189 pixels when the baseline was made
    pl.close()
    del linear


@needs_display
def test_name_replacement_baseline(spx, post, check_baseline):
    """A second add_volume with the same name replaces the first (volume and scalar bar)."""
    import tetvolume

    pl = _plotter()
    tetvolume.add_volume(pl, post, scalars="Pressure", name="data", cmap="Reds",
                         scalar_bar_args=dict(title="first", color="white", vertical=True))
    actor = tetvolume.add_volume(pl, spx, name="data", cmap="viridis", clim=(0.0, 1.5),
                                 opacity="sigmoid_5",
                                 scalar_bar_args=dict(title="second", color="white",
                                                      vertical=True, n_labels=3, fmt="%.1f",
                                                      position_x=0.74, width=0.1))
    assert pl.renderer.GetVolumes().GetNumberOfItems() == 1
    assert list(pl.scalar_bars.keys()) == ["second"]
    img = _shoot(pl, SPX_VIEW)
    check_baseline(img, "python_add_volume_name_replaced.png")
    pl.remove_scalar_bar()
    assert_exact(pl.screenshot(return_img=True), pl, actor)
    pl.close()


@needs_display
@pytest.mark.parametrize("method", ["raycast", "projection"])
def test_opacity_array_baseline(spx, check_baseline, method):
    """An opacity array interpolated over the colormap: two shells of the field."""
    import tetvolume

    if method == "projection" and getattr(tetvolume, "vtkGPUCellProjectionMapper", None) is None:
        pytest.skip("tetvolume.vtkGPUCellProjectionMapper is not in this build yet")
    pl = _plotter()
    opacity = np.array([0.0, 0.0, 0.9, 0.0, 0.0, 0.6, 0.0, 0.0])
    actor = tetvolume.add_volume(pl, spx, method=method, cmap="turbo", opacity=opacity,
                                 clim=(0.0, 2.2), show_scalar_bar=False)
    img = _shoot(pl, SPX_VIEW)
    _rendered_ok(actor, 12936)
    check_baseline(img, "python_add_volume_opacity_array.png")
    assert_exact(img, pl, actor, max_error=2 if method == "raycast" else 4)
    pl.close()


@needs_display
@pytest.mark.parametrize("method", ["raycast", "projection"])
def test_shade_is_exact(spx, method):
    """shade=True under pyvista's light kit: lit, and within 2/255 of the exact reference."""
    import tetvolume

    images = []
    for shade in (False, True):
        pl = _plotter()
        actor = tetvolume.add_volume(pl, spx, method=method, shade=shade, ambient=0.2,
                                     diffuse=0.9, specular=0.6, specular_power=20.0,
                                     opacity="sigmoid_10", show_scalar_bar=False)
        img = _shoot(pl, SPX_VIEW)
        _rendered_ok(actor, 12936)
        assert_exact(img, pl, actor, max_error=2)
        images.append(img.astype(int))
        pl.close()
    # Shading changes the picture: light and shadow across the layers.
    assert np.abs(images[0] - images[1]).max() > 40


@needs_display
def test_render_uses_our_mapper_once_shown(spx):
    """render=True after show(): one render, by our mapper; render=False: none."""
    import tetvolume

    pl = _plotter()
    pl.show(auto_close=False)
    renders = []
    pl.render_window.AddObserver("EndEvent", lambda *a: renders.append(pl.mapper))
    tetvolume.add_volume(pl, spx, show_scalar_bar=False, render=False)
    assert renders == []
    actor = tetvolume.add_volume(pl, spx, show_scalar_bar=False, reset_camera=False)
    assert len(renders) == 1 and renders[0] is actor.mapper
    assert actor.mapper.GetLastPasses() >= 1
    pl.close()


def test_errors(spx):
    import pyvista
    from pyvista.core.errors import MissingDataError

    import tetvolume

    pl = _plotter()
    with pytest.raises(TypeError, match="not 3D"):
        tetvolume.add_volume(pl, pyvista.Sphere())
    with pytest.raises(ValueError, match="no 3D cells"):
        tetvolume.add_volume(pl, pyvista.Sphere().cast_to_unstructured_grid())
    with pytest.raises(KeyError, match="not present"):
        tetvolume.add_volume(pl, spx, scalars="nope")
    bare = pyvista.UnstructuredGrid(spx.cells, spx.celltypes, spx.points)
    with pytest.raises(MissingDataError, match="No scalars"):
        tetvolume.add_volume(pl, bare)
    with pytest.raises(ValueError, match="composite.*maximum"):
        tetvolume.add_volume(pl, spx, blending="additive")
    with pytest.raises(ValueError, match="method"):
        tetvolume.add_volume(pl, spx, method="splat")
    with pytest.raises(ValueError, match="Opacity transfer function"):
        tetvolume.add_volume(pl, spx, opacity="nope")
    with pytest.raises(ValueError, match="colormap"):
        tetvolume.add_volume(pl, spx, cmap="no_such_colormap")
    with pytest.raises(TypeError, match="no_such_option"):
        tetvolume.add_volume(pl, spx, no_such_option=1)
    with pytest.raises(TypeError, match="scalars"):
        tetvolume.add_volume(pl, spx, scalar="scalars")
    with pytest.raises(ValueError, match="match"):
        tetvolume.add_volume(pl, spx, scalars=np.zeros(7))
    with pytest.raises(TypeError, match="takes a pyvista or VTK dataset"):
        tetvolume.add_volume(pl, "spx.vtk")
    assert pl.renderer.GetVolumes().GetNumberOfItems() == 0  # nothing half-added

    pl.close()


@needs_display
@pytest.mark.parametrize("which", ["spx", "post"])
def test_one_line_switch_gives_pyvistas_picture(spx, post, which):
    """pl.add_volume(mesh, **kw) and tetvolume.add_volume(pl, mesh, **kw): one picture.

    pyvista's own mapper (vtkUnstructuredGridVolumeRayCastMapper) samples and
    is speckled where ours integrates exactly, so the bound is what that
    mapper allows: 43.4 dB (SPX) and 47.5 dB (post) when this was written.
    """
    import tetvolume
    from tetvolume.images import compare

    mesh, kw, view = {
        "spx": (spx, dict(cmap="viridis", opacity="linear", clim=(0.0, 1.5)), SPX_VIEW),
        "post": (post, dict(scalars="Pressure", cmap="viridis", opacity="sigmoid",
                            clim=(0.4, 1.6)), POST_VIEW)}[which]
    images = []
    for add in (lambda pl: pl.add_volume(mesh, show_scalar_bar=False, **kw),
                lambda pl: tetvolume.add_volume(pl, mesh, show_scalar_bar=False, **kw)):
        pl = _plotter()
        add(pl)
        images.append(_shoot(pl, view))
        pl.close()
    assert images[1].max() > 50
    assert compare(images[0], images[1]).psnr >= 40.0
