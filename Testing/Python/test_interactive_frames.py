"""Interactive frames from Python: the image sample distance settings are
wrapped (set, get, clamped) on both mappers, and a high desired update rate
gives a coarse frame whose still render is the full frame again."""

import pytest

from conftest import needs_display


@pytest.mark.parametrize("name", ["vtkGPUTetraRayCastMapper", "vtkGPUCellProjectionMapper"])
def test_settings_are_wrapped_and_clamped(name):
    import tetvolume
    m = getattr(tetvolume, name)()
    assert m.GetAutoAdjustSampleDistances() == 1
    assert (m.GetImageSampleDistance(), m.GetMinimumImageSampleDistance(),
            m.GetMaximumImageSampleDistance()) == (1.0, 1.0, 10.0)
    m.SetImageSampleDistance(0.0)
    assert m.GetImageSampleDistance() == pytest.approx(0.1)
    m.SetMaximumImageSampleDistance(1e6)
    assert m.GetMaximumImageSampleDistance() == 100.0
    m.SetMinimumImageSampleDistance(2.0)
    assert m.GetMinimumImageSampleDistance() == 2.0
    m.AutoAdjustSampleDistancesOff()
    assert m.GetAutoAdjustSampleDistances() == 0
    assert m.GetLastImageSampleDistance() == 1.0


@needs_display
@pytest.mark.parametrize("method", ["raycast", "projection"])
def test_high_update_rate_gives_coarse_frame_then_full_still(spx_path, method):
    import numpy as np
    from tetvolume import mappers, readers
    from tetvolume.bench.window import open_window, read_rgb
    from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkVolume,
                                             vtkVolumeProperty)
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
    data = readers.read_dataset(spx_path)
    lo, hi = data.GetPointData().GetScalars().GetRange()
    prop = vtkVolumeProperty()
    color = vtkColorTransferFunction()
    color.AddRGBPoint(lo, 0.2, 0.3, 1.0)
    color.AddRGBPoint(hi, 1.0, 0.6, 0.1)
    opacity = vtkPiecewiseFunction()
    opacity.AddPoint(lo, 0.0)
    opacity.AddPoint(hi, 1.0)
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(0.1 * data.GetLength())
    mapper, _ = mappers.new_mapper(method)
    mapper.SetInputData(data)
    win, ren = open_window(160)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    ren.AddVolume(volume)
    ren.ResetCamera()
    still = read_rgb(win)
    assert mapper.GetLastImageSampleDistance() == 1.0
    win.SetDesiredUpdateRate(1e4)  # 0.1 ms: every frame is longer
    win.Render()
    coarse = read_rgb(win)
    assert mapper.GetLastImageSampleDistance() > 1.5
    assert not np.array_equal(coarse, still)
    win.SetDesiredUpdateRate(0.0001)
    again = read_rgb(win)
    assert mapper.GetLastImageSampleDistance() == 1.0
    assert np.array_equal(again, still)
    win.Finalize()
