"""tetvolume.add_volume against pyvista.Plotter.add_volume, parameter by parameter.

Every parameter of pyvista's add_volume (inspect.signature, pyvista 0.46.5)
has cases here: "same" (pyvista's add_volume and ours leave the same scene:
transfer functions, lookup table, scalars and their association, volume
property, actor, camera, scalar bars), "refused" (an error saying why, and
nothing added) or "warned" (a warning saying it has no effect, and otherwise
the same scene).  A parameter pyvista gains and this file does not classify
fails test_every_parameter_of_pyvista_is_classified.  Nothing here renders:
the pictures are in test_add_volume.py.
"""

import inspect
import re

import numpy as np
import pytest

SIZE = (200, 200)


def _spx(spx_path):
    import pyvista

    return pyvista.read(spx_path)


def _both_associations(spx):
    """SPX with a point array and a cell array both called 'f' (for preference=)."""
    mesh = spx.copy()
    mesh.point_data["f"] = mesh.points[:, 2]
    mesh.cell_data["f"] = np.linspace(-1.0, 1.0, mesh.n_cells)
    return mesh


def _structured():
    import pyvista

    x, y, z = np.meshgrid(np.linspace(0, 2, 6), np.linspace(0, 1, 5), np.linspace(0, 1, 4),
                          indexing="ij")
    grid = pyvista.StructuredGrid(x + 0.2 * y, y, z)
    grid.point_data["d"] = np.sqrt(grid.points[:, 0] ** 2 + grid.points[:, 1] ** 2)
    return grid


def _image():
    import pyvista

    image = pyvista.ImageData(dimensions=(6, 5, 4), spacing=(0.5, 0.5, 0.5))
    image.point_data["r"] = np.linalg.norm(image.points - image.center, axis=1)
    return image


ROTATE = np.array([[0.0, -1.0, 0.0, 1.0], [1.0, 0.0, 0.0, 2.0], [0.0, 0.0, 1.5, -1.0],
                   [0.0, 0.0, 0.0, 1.0]])

# (parameter, case id, kwargs or a function of the SPX mesh -> (volume, kwargs), expectation)
# with expectation "same", ("refused", exception, match) or ("warned", match).
CASES = [
    ("volume", "unstructured", {}, "same"),
    ("volume", "structured", lambda m: (_structured(), {}), "same"),
    ("volume", "image", lambda m: (_image(), {}), "same"),
    ("volume", "numpy", lambda m: (np.arange(60.0).reshape(5, 4, 3), {}), "same"),
    ("scalars", "name", {"scalars": "scalars"}, "same"),
    ("scalars", "point array", lambda m: (m, {"scalars": m.points[:, 0]}), "same"),
    ("scalars", "cell array", lambda m: (m, {"scalars": np.arange(m.n_cells) % 7.0}), "same"),
    ("scalars", "rgba", lambda m: (m, {"scalars": np.zeros((m.n_points, 4), np.uint8)}),
     ("refused", ValueError, "RGBA")),
    ("clim", "pair", {"clim": (0.2, 1.8)}, "same"),
    ("clim", "float", {"clim": 1.5}, "same"),
    ("resolution", "numpy", lambda m: (np.arange(60.0).reshape(5, 4, 3),
                                       {"resolution": (0.5, 1.0, 2.0)}), "same"),
    ("resolution", "dataset", {"resolution": (2.0, 2.0, 2.0)}, ("warned", "resolution")),
    ("opacity", "preset", {"opacity": "sigmoid"}, "same"),
    ("opacity", "reversed preset", {"opacity": "geom_r"}, "same"),
    ("opacity", "float", {"opacity": 0.4}, "same"),
    ("opacity", "array", {"opacity": np.array([0.0, 0.8, 0.1, 0.6, 0.0])}, "same"),
    ("n_colors", "7", {"n_colors": 7}, "same"),
    ("cmap", "name", {"cmap": "magma"}, "same"),
    ("cmap", "list", {"cmap": ["red", "white", "blue"]}, "same"),
    ("flip_scalars", "True", {"flip_scalars": True, "cmap": "viridis"}, "same"),
    ("reset_camera", "False", {"reset_camera": False}, "same"),
    ("reset_camera", "True", {"reset_camera": True}, "same"),
    ("name", "named", {"name": "pressure volume"}, "same"),
    ("ambient", "0.3", {"ambient": 0.3}, "same"),
    ("categories", "True", lambda m: (m, {"scalars": np.arange(m.n_points) % 4.0,
                                          "categories": True}), "same"),
    ("categories", "5", {"categories": 5}, "same"),
    ("culling", "backface", {"culling": "backface"}, ("warned", "culling")),
    ("multi_colors", "False", {"multi_colors": False}, "same"),
    ("multi_colors", "True", {"multi_colors": True}, ("refused", ValueError, "multi_colors")),
    ("blending", "maximum", {"blending": "maximum"}, "same"),
    ("blending", "max", {"blending": "max"}, "same"),
    ("blending", "additive", {"blending": "additive"},
     ("refused", ValueError, "composite.*maximum")),
    ("blending", "minimum", {"blending": "minimum"}, ("refused", ValueError, "composite.*maximum")),
    ("blending", "average", {"blending": "average"}, ("refused", ValueError, "composite.*maximum")),
    ("mapper", "None", {"mapper": None}, "same"),
    ("mapper", "ugrid", {"mapper": "ugrid"}, ("refused", TypeError, "method=")),
    ("mapper", "smart", {"mapper": "smart"}, ("refused", TypeError, "method=")),
    ("scalar_bar_args", "dict", {"scalar_bar_args": {"title": "SPX", "n_labels": 3,
                                                     "vertical": True, "color": "red"}}, "same"),
    ("show_scalar_bar", "False", {"show_scalar_bar": False}, "same"),
    ("annotations", "dict", {"annotations": {0.5: "low", 2.0: "high"}}, "same"),
    ("pickable", "False", {"pickable": False}, "same"),
    ("preference", "point", lambda m: (_both_associations(m), {"scalars": "f"}), "same"),
    ("preference", "cell", lambda m: (_both_associations(m), {"scalars": "f",
                                                              "preference": "cell"}), "same"),
    ("opacity_unit_distance", "0.3", {"opacity_unit_distance": 0.3}, "same"),
    ("shade", "True", {"shade": True}, "same"),
    ("diffuse", "0.4", {"diffuse": 0.4}, "same"),
    ("specular", "0.6", {"specular": 0.6}, "same"),
    ("specular_power", "30", {"specular_power": 30.0}, "same"),
    ("render", "False", {"render": False}, "same"),
    ("render", "None", {"render": None}, "same"),
    ("user_matrix", "affine", {"user_matrix": ROTATE}, "same"),
    ("log_scale", "True", lambda m: (m, {"scalars": 10.0 ** (2 * m["scalars"]),
                                         "log_scale": True}), "same"),
    ("kwargs", "rng", {"rng": (0.3, 1.2)}, "same"),
    ("kwargs", "colormap", {"colormap": "plasma"}, "same"),
    ("kwargs", "backface_culling", {"backface_culling": True}, ("warned", "culling")),
    ("kwargs", "unknown", {"no_such_option": 1}, ("refused", TypeError, "no_such_option")),
    ("kwargs", "scalar", {"scalar": "scalars"}, ("refused", TypeError, "scalars")),
]


def test_every_parameter_of_pyvista_is_classified():
    import pyvista

    from tetvolume.plotting import PARAMETERS

    theirs = set(inspect.signature(pyvista.Plotter.add_volume).parameters) - {"self"}
    assert theirs == {case[0] for case in CASES}, "classify pyvista's new add_volume parameters"
    assert theirs == set(PARAMETERS)
    for name, (status, why) in PARAMETERS.items():
        kinds = {case[3] if case[3] == "same" else case[3][0] for case in CASES if case[0] == name}
        assert status in ("pyvista", "refused", "warned") and why
        if status == "refused":
            assert "refused" in kinds, name
        elif status == "warned":
            assert "warned" in kinds, name


def _lut_state(lut):
    from vtkmodules.util.numpy_support import vtk_to_numpy

    annotations = [(lut.GetAnnotatedValue(i).ToString(), lut.GetAnnotation(i))
                   for i in range(lut.GetNumberOfAnnotatedValues())]
    return dict(table=vtk_to_numpy(lut.GetTable()).tolist(), range=tuple(lut.GetRange()),
                scale=lut.GetScale(), annotations=annotations)


def _tf_state(prop, lo, hi, n=97):
    x = np.linspace(lo, hi, n)
    color = [prop.GetRGBTransferFunction().GetColor(v) for v in x]
    opacity = [prop.GetScalarOpacity().GetValue(v) for v in x]
    return np.round(np.array(color), 12).tolist(), np.round(opacity, 12).tolist()


def _name(name):
    """An actor name without the address of the mesh copy pyvista names it after."""
    return re.sub(r"\((Addr=)?0x[0-9a-f]+\)", "(address)", name)


def _scene(pl, actor):
    """Everything pyvista's add_volume decides, as plain values."""
    from vtkmodules.util.numpy_support import vtk_to_numpy

    mapper, prop = actor.mapper, actor.prop
    data = mapper.GetInputDataObject(0, 0)
    lo, hi = mapper.scalar_range
    attrs = data.GetPointData() if mapper.GetScalarMode() in (0, 1, 3) else data.GetCellData()
    scalars = attrs.GetScalars()
    bars = {}
    for title, bar in pl.scalar_bars.items():
        bars[title] = dict(labels=bar.GetNumberOfLabels(), orientation=bar.GetOrientation(),
                           position=tuple(bar.GetPosition()), size=tuple(bar.GetPosition2()),
                           color=tuple(bar.GetTitleTextProperty().GetColor()),
                           same_lut=bar.GetLookupTable() is mapper.lookup_table)
    camera = pl.camera
    return dict(
        data=(data.GetClassName(), data.GetNumberOfPoints(), data.GetNumberOfCells()),
        scalar_mode=mapper.GetScalarMode(), array=(mapper.GetArrayAccessMode(),
                                                   mapper.GetArrayName()),
        scalars=(scalars.GetName(), np.round(vtk_to_numpy(scalars).astype(float), 9).tolist()),
        scalar_range=tuple(mapper.scalar_range), blend=mapper.GetBlendMode(),
        lut=_lut_state(mapper.lookup_table),
        tf=_tf_state(prop, lo - 0.1 * abs(hi - lo), hi + 0.1 * abs(hi - lo)),
        prop=(prop.GetScalarOpacityUnitDistance(), prop.GetShade(), prop.GetAmbient(),
              prop.GetDiffuse(), prop.GetSpecular(), prop.GetSpecularPower(),
              prop.GetInterpolationType(), prop.GetIndependentComponents()),
        actor=(_name(actor.name), actor.GetPickable(), actor.user_matrix.tolist(),
               tuple(actor.GetScale()), tuple(actor.GetPosition())),
        volumes=pl.renderer.GetVolumes().GetNumberOfItems(),
        names=sorted(_name(n) for n in pl.actors), bars=bars,
        camera=(camera.position, camera.focal_point, camera.up, camera.view_angle),
    )


def _plotter():
    import pyvista

    return pyvista.Plotter(off_screen=True, window_size=SIZE)


def _arguments(spx, kwargs):
    if callable(kwargs):
        return kwargs(spx)
    return spx, dict(kwargs)


@pytest.mark.parametrize("param,case,kwargs,expect", CASES,
                         ids=[f"{c[0]}-{c[1]}" for c in CASES])
def test_parameter(spx_path, param, case, kwargs, expect):
    import warnings

    import tetvolume

    spx = _spx(spx_path)
    volume, kw = _arguments(spx, kwargs)
    ours = _plotter()
    if expect != "same" and expect[0] == "refused":
        with pytest.raises(expect[1], match=expect[2]):
            tetvolume.add_volume(ours, volume, **kw)
        assert ours.renderer.GetVolumes().GetNumberOfItems() == 0  # nothing half-added
        assert len(ours.scalar_bars) == 0 and ours.mapper is None
        ours.close()
        return
    with warnings.catch_warnings(record=True) as record:
        warnings.simplefilter("always")
        actor = tetvolume.add_volume(ours, volume, **kw)
    said = [str(w.message) for w in record if "tetvolume" in str(w.message)]
    if expect == "same":
        assert said == []
    else:
        assert len(said) == 1 and re.search(expect[1], said[0])  # said once
    assert isinstance(actor.mapper, (tetvolume.vtkGPUTetraRayCastMapper))
    assert ours.mapper is actor.mapper
    mine = _scene(ours, actor)
    ours.close()

    theirs = _plotter()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        reference = theirs.add_volume(volume, **kw)
    expected = _scene(theirs, reference)
    theirs.close()
    for key in expected:
        assert mine[key] == expected[key], key
    # What only the mapper pyvista chose decides: the opacity convention.
    from vtkmodules.vtkRenderingVolume import vtkUnstructuredGridVolumeMapper

    convention = (actor.mapper.UNSTRUCTURED_GRID_OPACITY
                  if isinstance(reference.mapper, vtkUnstructuredGridVolumeMapper)
                  else actor.mapper.GPU_RAY_CAST_OPACITY)
    assert actor.mapper.GetOpacityConvention() == convention


def test_name_replaces_the_earlier_volume_and_its_scalar_bar(spx_path):
    import tetvolume

    spx = _spx(spx_path)
    pl = _plotter()
    first = tetvolume.add_volume(pl, spx, name="v", scalar_bar_args={"title": "first"})
    second = tetvolume.add_volume(pl, spx, name="v", cmap="magma",
                                  scalar_bar_args={"title": "second"})
    assert pl.renderer.GetVolumes().GetNumberOfItems() == 1
    assert pl.renderer.GetVolumes().IsItemPresent(second) and first is not second
    assert list(pl.scalar_bars.keys()) == ["second"]
    pl.close()


def test_scalar_bar_range_updates_reach_our_mapper(spx_path):
    import tetvolume

    pl = _plotter()
    actor = tetvolume.add_volume(pl, _spx(spx_path))
    assert pl.scalar_bars._scalar_bar_mappers["scalars"] == [actor.mapper]
    pl.update_scalar_bar_range((0.25, 0.75))
    assert actor.mapper.scalar_range == (0.25, 0.75)
    assert actor.mapper.lookup_table.GetRange() == (0.25, 0.75)
    pl.close()


def test_multiblock_is_merged_into_one_volume(spx_path):
    import pyvista

    import tetvolume

    spx = _spx(spx_path)
    halves = pyvista.MultiBlock([spx.extract_cells(range(0, 6000)),
                                 spx.extract_cells(range(6000, spx.n_cells))])
    pl = _plotter()
    actor = tetvolume.add_volume(pl, halves, show_scalar_bar=False)
    assert pl.renderer.GetVolumes().GetNumberOfItems() == 1
    assert actor.mapper.GetInput().GetNumberOfCells() == spx.n_cells
    pl.close()


def test_plain_vtk_dataset(spx_path):
    from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid

    import tetvolume

    raw = vtkUnstructuredGrid()
    raw.ShallowCopy(_spx(spx_path))
    pl = _plotter()
    actor = tetvolume.add_volume(pl, raw, show_scalar_bar=False)
    assert actor.mapper.GetInput().GetNumberOfCells() == 12936
    pl.close()


def test_vector_scalars_magnitude_or_component(spx_path):
    import tetvolume

    spx = _spx(spx_path)
    spx.point_data["v"] = np.column_stack([spx["scalars"], 2.0 * spx["scalars"], spx.points[:, 0]])
    pl = _plotter()
    a = tetvolume.add_volume(pl, spx, scalars="v")
    values = np.asarray(a.mapper.GetInput().GetPointData().GetScalars())
    assert np.allclose(values, np.linalg.norm(spx["v"], axis=1))
    assert "v" in pl.scalar_bars  # titled by the array, not 'Data'
    b = tetvolume.add_volume(pl, spx, scalars="v", component=2, show_scalar_bar=False)
    values = np.asarray(b.mapper.GetInput().GetPointData().GetScalars())
    assert np.allclose(values, spx.points[:, 0])
    with pytest.raises(ValueError, match="out of range"):
        tetvolume.add_volume(pl, spx, scalars="v", component=3)
    with pytest.raises(ValueError, match="one component"):
        tetvolume.add_volume(pl, spx, scalars="scalars", component=0)
    pl.close()


def test_our_own_keywords(spx_path):
    import tetvolume

    spx = _spx(spx_path)
    pl = _plotter()
    a = tetvolume.add_volume(pl, spx, opacity_convention="gpu_ray_cast")
    assert a.mapper.GetOpacityConvention() == a.mapper.GPU_RAY_CAST_OPACITY
    b = tetvolume.add_volume(pl, spx, method="projection", blending="maximum")
    assert isinstance(b.mapper, tetvolume.vtkGPUCellProjectionMapper)
    assert b.mapper.GetBlendMode() == b.mapper.MAXIMUM_INTENSITY_BLEND
    with pytest.raises(ValueError, match="method"):
        tetvolume.add_volume(pl, spx, method="splat")
    with pytest.raises(ValueError, match="opacity_convention"):
        tetvolume.add_volume(pl, spx, opacity_convention="other")
    assert pl.renderer.GetVolumes().GetNumberOfItems() == 2
    pl.close()


def test_positional_arguments_as_pyvista(spx_path):
    """pyvista's order (volume, scalars, clim, ...), deprecated there but still taken."""
    import warnings

    import tetvolume

    spx = _spx(spx_path)
    pl = _plotter()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        a = tetvolume.add_volume(pl, spx, "scalars", (0.1, 0.9))
    assert a.mapper.scalar_range == (0.1, 0.9)
    with pytest.raises(TypeError, match="add_volume"):
        tetvolume.add_volume(pl, spx, "scalars", scalars="scalars")
    pl.close()
