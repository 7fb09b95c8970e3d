"""Clipping planes from Python: tetvolume.add_volume_clip_plane (pyvista's plane widget) and the CLI's --clip."""

import numpy as np
import pytest
from conftest import needs_display
from test_add_volume import POST_VIEW, _plotter, _shoot, assert_exact


@pytest.fixture
def post(post_path):
    import pyvista

    return pyvista.read(post_path)


@needs_display
@pytest.mark.parametrize("method", ["raycast", "projection"])
def test_clip_plane_widget_cuts_exactly_and_follows_the_widget(post, method):
    import pyvista

    import tetvolume

    pl = _plotter()
    widget = tetvolume.add_volume_clip_plane(pl, post, normal=(1.0, 0.3, 0.0), method=method,
                                             scalars="Pressure", opacity="linear",
                                             show_scalar_bar=False)
    [actor] = [a for a in pl.actors.values() if isinstance(a, pyvista.plotting.volume.Volume)]
    planes = actor.mapper.GetClippingPlanes()
    assert planes.GetNumberOfItems() == 1
    assert np.allclose(planes.GetItem(0).GetNormal(), np.array([1.0, 0.3, 0.0]) / np.hypot(1, 0.3))
    assert np.allclose(planes.GetItem(0).GetOrigin(), post.center)
    widget.Off()  # the widget's own outline is no part of the exact picture
    img = _shoot(pl, POST_VIEW)
    assert_exact(img, pl, actor)
    # Moving the widget (as a drag ending would) moves the plane.
    widget.SetNormal(0.0, -0.4, 1.0)
    widget.SetOrigin(*post.center)
    widget.InvokeEvent("EndInteractionEvent")
    assert np.allclose(planes.GetItem(0).GetNormal(), np.array([0.0, -0.4, 1.0]) / np.hypot(0.4, 1))
    pl.render()  # as the interaction's own render would
    img2 = pl.screenshot(return_img=True)
    assert_exact(img2, pl, actor)
    assert np.abs(img2.astype(int) - img.astype(int)).max() > 50
    pl.close()


@needs_display
def test_clip_plane_invert_and_value(post):
    import tetvolume

    pl = _plotter()
    volume = tetvolume.add_volume(pl, post, scalars="Pressure", opacity="linear",
                                  show_scalar_bar=False)
    widget = tetvolume.add_volume_clip_plane(pl, volume, normal="z", invert=True, value=0.1,
                                             origin=post.center)
    plane = volume.mapper.GetClippingPlanes().GetItem(0)
    assert np.allclose(plane.GetNormal(), (0.0, 0.0, -1.0))
    assert np.allclose(plane.GetOrigin(), np.array(post.center) + (0.0, 0.0, -0.1))
    widget.Off()
    assert_exact(_shoot(pl, POST_VIEW), pl, volume)
    pl.close()


@needs_display
def test_clip_plane_refuses_other_volumes(post):
    import tetvolume

    pl = _plotter()
    theirs = pl.add_volume(post, scalars="Pressure", show_scalar_bar=False)
    with pytest.raises(TypeError, match="no TetVolume mapper"):
        tetvolume.add_volume_clip_plane(pl, theirs)
    ours = tetvolume.add_volume(pl, post, scalars="Pressure", show_scalar_bar=False, name="ours")
    with pytest.raises(TypeError, match="unexpected keyword"):
        tetvolume.add_volume_clip_plane(pl, ours, cmap="viridis")
    pl.close()


@needs_display
def test_offscreen_scene_clip_planes_are_exact(post_path):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonDataModel import vtkImageData

    import tetvolume
    from tetvolume import readers, render, transfer

    data = readers.read_dataset(post_path)
    lut = transfer.make_lookup_table(cmap="viridis", opacity=transfer.parse_opacity("linear"),
                                     clim=data.GetPointData().GetArray("Pressure").GetRange())
    prop = transfer.make_volume_property(lut, transfer.default_opacity_unit_distance(data))
    for method in ("raycast", "projection"):
        scene = render.OffscreenScene(data, method, prop, "point", "Pressure", size=(160, 160))
        try:
            c = data.GetCenter()
            scene.set_clip_planes([(*c, 1.0, 0.2, 0.0), (c[0], c[1], c[2] + 0.3, 0.0, 0.0, -1.0)])
            scene.set_view(30.0, 20.0, 1.2)
            scene.render()
            img = scene.read_rgb().astype(int)
            ref = tetvolume.vtkTetVolumeReference()
            ref.SetInputData(data)
            ref.SetScalarArrayName("Pressure")
            ref.SetProperty(prop)
            ref.SetCamera(scene.renderer.GetActiveCamera())
            ref.SetClippingPlanes(scene.mapper.GetClippingPlanes())
            ref.SetSize(160, 160)
            assert ref.Render()
            rgb = vtkImageData()
            tetvolume.vtkTetVolumeReference.CompositeOverBackground(ref.GetOutput(), [0, 0, 0], rgb)
            exact = vtk_to_numpy(rgb.GetPointData().GetScalars()).reshape(160, 160, 3)[::-1]
            assert exact.max() > 50
            assert np.abs(img - exact.astype(int)).max() <= 2, method
        finally:
            scene.close()


@needs_display
def test_cli_clip(run_cli, post_path, tmp_path):
    from test_cli import ok, read_rgb

    size = ("--size", "120", "120", "--elevation", "30")
    ok(run_cli("render", post_path, "-o", tmp_path / "all.png", *size, "--quiet"))
    ok(run_cli("render", post_path, "-o", tmp_path / "cut.png", *size, "--quiet",
               "--clip", "0", "0", "0", "1", "0", "0", "--clip", "0", "0", "0.5", "0", "0", "-1"))
    ok(run_cli("render", post_path, "-o", tmp_path / "rest.png", *size, "--quiet",
               "--clip", "0", "0", "0", "-1", "0", "0"))
    full, cut, rest = (read_rgb(tmp_path / f"{n}.png").astype(int) for n in ("all", "cut", "rest"))
    # Pictures, not empty, each less than the whole (exactness: the test above).
    assert cut.max() > 20 and rest.max() > 20
    assert (cut.sum(axis=2) > 0).sum() < 0.8 * (full.sum(axis=2) > 0).sum()
    assert np.abs(cut - full).max() > 20 and np.abs(rest - full).max() > 20


@pytest.mark.parametrize("args, phrase", [
    (["--clip", "0", "0", "0", "0", "0", "0"], "the normal is zero"),
    (["--clip", "0", "0", "0", "1", "0", "0"] * 7, "at most 6 clipping planes"),
    (["--clip", "0", "0", "0", "1", "0", "0", "--method", "vtk-pt"], "ignore clipping planes"),
])
def test_cli_clip_errors(run_cli, post_path, tmp_path, args, phrase):
    from test_cli import one_line_error

    one_line_error(run_cli("render", post_path, "-o", tmp_path / "x.png", *args), phrase)


@needs_display
def test_gallery_lox_post_cut_open_baseline(data_dir, check_baseline):
    """The README's picture: LOX post as the demo draws it, and cut open along the flow."""
    from tetvolume import demo, readers, render, transfer

    data = readers.read_dataset(data_dir / "lox-post" / "postxyz.bin",
                                data_dir / "lox-post" / "postq.bin")
    assoc, name = readers.select_scalars(data, None, "lox")
    clim = transfer.resolve_clim(None, render.scalar_values(data, assoc, name))
    prop = transfer.demo_property(clim, transfer.default_opacity_unit_distance(data))
    scene = render.OffscreenScene(data, "raycast", prop, assoc, name, size=(320, 320))
    try:
        pictures = []
        # The plane through the post's axis, along the flow: the wake cut open.
        for planes in ([], [(*data.GetCenter(), 0.0, 1.0, 0.0)]):
            scene.set_clip_planes(planes)
            scene.set_view(**demo.DEMO_VIEW)
            scene.render()
            pictures.append(scene.read_rgb())
    finally:
        scene.close()
    check_baseline(np.hstack(pictures), "python_clip_lox_post.png")
