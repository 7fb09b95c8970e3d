"""A real pyvista.Plotter window (on the X display) with our volume while the user drags.

The drag is simulated through the window's interactor (pyvista's trackball
style): a left-button press, mouse moves, a release.  The style renders each
move at the interactor's desired update rate and a still frame on release.
With AutoAdjustSampleDistances (on by default) an interactive frame may run
at a coarser image sampling (here at most 2, MaximumImageSampleDistance);
a frame at 1, and the still frame always, must be the full picture, and a
coarser one close to it; all of them are compared with an off-screen
plotter rendering the same camera.
"""

import numpy as np
import pytest
from conftest import needs_display

SIZE = (200, 200)
# SPX's frames at distance 2 measured 42.7-43.6 dB (both mappers, llvmpipe).
MIN_COARSE_PSNR = 40.0


def _grab(window):
    """The window's last frame, (h, w, 3) uint8, top row first; no new render."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter

    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ShouldRerenderOff()
    grab.ReadFrontBufferOff()
    grab.SetInputBufferTypeToRGB()
    grab.Update()
    image = grab.GetOutput()
    w, h, _ = image.GetDimensions()
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, 3)[::-1].copy()


def _add(pl, mesh, method):
    import tetvolume

    pl.background_color = "black"
    return tetvolume.add_volume(pl, mesh, method=method, cmap="viridis", clim=(0.0, 1.5),
                                opacity_unit_distance=0.5, show_scalar_bar=False)


@needs_display
@pytest.mark.parametrize("method", ["raycast", "projection"])
def test_dragging_a_real_window(spx_path, method):
    import pyvista

    import tetvolume

    if method == "projection" and getattr(tetvolume, "vtkGPUCellProjectionMapper", None) is None:
        pytest.skip("tetvolume.vtkGPUCellProjectionMapper is not in this build yet")
    spx = pyvista.read(spx_path)
    pl = pyvista.Plotter(off_screen=False, window_size=SIZE)  # pyvista's default MSAA
    actor = _add(pl, spx, method)
    actor.mapper.SetMaximumImageSampleDistance(2.0)
    pl.view_vector((1.0, -0.8, 0.5), viewup=(0.0, 0.0, 1.0))
    frames = []

    def on_render(window, event):
        mapper = actor.mapper
        frames.append(dict(rate=window.GetDesiredUpdateRate(), error=mapper.GetLastInputError(),
                           passes=mapper.GetLastPasses(), mapper=pl.mapper,
                           distance=mapper.GetLastImageSampleDistance()))

    pl.show(auto_close=False, interactive_update=True)
    window, iren = pl.render_window, pl.iren.interactor
    assert not window.GetOffScreenRendering() and window.GetMultiSamples() > 1
    window.AddObserver("EndEvent", on_render)
    interactive, still = iren.GetDesiredUpdateRate(), iren.GetStillUpdateRate()
    assert interactive > still

    x, y = SIZE[0] // 2, SIZE[1] // 2
    iren.SetEventInformation(x, y, 0, 0)
    iren.InvokeEvent("LeftButtonPressEvent")
    moves = []
    for i in range(1, 5):
        iren.SetEventInformation(x + 9 * i, y + 4 * i, 0, 0)
        iren.InvokeEvent("MouseMoveEvent")
        moves.append((pl.camera_position, _grab(window), dict(frames[-1])))
    iren.InvokeEvent("LeftButtonReleaseEvent")
    still_camera, still_image, still_frame = pl.camera_position, _grab(window), frames[-1]
    pl.close()

    # Each move rendered once, at the interactive rate, with our mapper.
    assert len({str(camera) for camera, _, _ in moves}) == len(moves)
    for _, image, frame in moves:
        assert frame["rate"] == interactive and frame["error"] == ""
        assert frame["passes"] >= 1 and frame["mapper"] is actor.mapper
        assert image.max() > 50
    assert still_frame["rate"] == still and still_frame["passes"] >= 1
    assert still_frame["distance"] == 1.0
    assert not np.array_equal(moves[0][1], moves[-1][1])  # the view turned

    # Frames at distance 1 are the full picture of their camera, coarser
    # ones close to it.
    from tetvolume.images import compare
    for camera, image, frame in moves + [(still_camera, still_image, still_frame)]:
        off = pyvista.Plotter(off_screen=True, window_size=SIZE)
        _add(off, spx, method)
        off.camera_position = camera
        expected = off.screenshot(return_img=True)
        off.close()
        assert 1.0 <= frame["distance"] <= 2.0
        if frame["distance"] == 1.0:
            assert np.array_equal(image, expected)
        else:
            psnr = compare(image, expected).psnr
            print(f"{method}: a frame at image sample distance {frame['distance']:.2f}, "
                  f"PSNR {psnr:.1f} dB against the full one")
            assert psnr >= MIN_COARSE_PSNR
