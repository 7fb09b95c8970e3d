"""pyvista integration: :func:`add_volume` is ``pyvista.Plotter.add_volume`` with our mapper.

A script written for pyvista switches with one line, same arguments::

    pl.add_volume(mesh, scalars="Pressure", cmap="viridis", opacity="sigmoid")
    tetvolume.add_volume(pl, mesh, scalars="Pressure", cmap="viridis", opacity="sigmoid")

pyvista's own ``add_volume`` (0.46.5) does all the work it does for any
volume: it copies the mesh (cell data averaged to the points), splits cells
that are not tetrahedra, picks the scalars and their association, builds the
lookup table (colormap, opacity preset or array, ``clim``, ``n_colors``,
``flip_scalars``, ``categories``, ``log_scale``, ``annotations``) and the
volume property, adds the volume (``name`` replaces an earlier actor,
``reset_camera``, ``pickable``, ``user_matrix``) and the scalar bar
(``scalar_bar_args``).  Then the volume gets a TetVolume mapper on the same
input, the same scalar selection, the same lookup table and scalar range, so
the picture is the one pyvista's mapper draws, integrated exactly and on the
GPU.  pyvista's mapper never renders.

What cannot apply (see :data:`PARAMETERS`, one entry for each of pyvista's
parameters): ``blending`` other than 'composite' or 'maximum' and any
``mapper=`` are refused; ``multi_colors=True`` is refused (a MultiBlock
becomes one mesh, merged, so that it composites exactly); ``culling`` warns
(a volume has no faces to cull; pyvista ignores it too); ``resolution`` for a
dataset warns (it only scales numpy arrays).  Direct RGBA scalars are refused.

Beyond pyvista (keyword only):

- ``method``: 'raycast' (``vtkGPUTetraRayCastMapper``) or 'projection'
  (``vtkGPUCellProjectionMapper``).
- ``opacity_convention``: 'unstructured_grid' or 'gpu_ray_cast'.  By default
  it is the convention of the mapper pyvista would have used: VTK's
  unstructured one for meshes, vtkGPUVolumeRayCastMapper's for ImageData and
  RectilinearGrid.
- Any VTK dataset (not only pyvista's) and a MultiBlock (merged).
- Vector scalars, which pyvista refuses: their magnitude, or ``component=i``.

Clipping planes: :func:`add_volume_clip_plane` is pyvista's
``add_volume_clip_plane`` (a plane widget on the volume) for meshes; or
``actor.mapper.AddClippingPlane(plane)`` as in VTK.

``shade=True`` lights the volume with the plotter's lights (``ambient``,
``diffuse``, ``specular``, ``specular_power``), exactly: each tet's constant
scalar gradient is its normal (point scalars; cell scalars stay unlit, and
VTK's unstructured grid mapper that pyvista uses does not shade at all).

Anti-aliasing is pyvista's: both mappers draw into a multisampled window
the picture they draw into a plain one.
"""

import inspect
import warnings

import numpy as np

from .render import mapper_class

#: What becomes of each parameter of ``pyvista.Plotter.add_volume`` (0.46.5):
#: "pyvista" (pyvista does it, our mapper draws the same picture),
#: "refused" (an error saying why), "warned" (kept, a warning says it has no
#: effect), with why.  Testing/Python/test_add_volume_parameters.py fails when
#: pyvista gains a parameter missing here.
PARAMETERS = {
    "volume": ("pyvista", "any 3D dataset; non-tetrahedral cells split; a MultiBlock merged; "
                          "a numpy array becomes pyvista's ImageData"),
    "scalars": ("pyvista", "name or array, point or cell; vectors by magnitude or component=; "
                           "direct RGBA refused (no direct-colour rendering)"),
    "clim": ("pyvista", "lookup table and scalar range"),
    "resolution": ("pyvista", "spacing of a numpy volume; warned for a dataset, which it "
                              "does not change"),
    "opacity": ("pyvista", "presets, a float or an array, in the lookup table"),
    "n_colors": ("pyvista", "lookup table (each colour is a transfer-function node)"),
    "cmap": ("pyvista", "lookup table"),
    "flip_scalars": ("pyvista", "lookup table"),
    "reset_camera": ("pyvista", "add_actor"),
    "name": ("pyvista", "replaces the actor of that name"),
    "ambient": ("pyvista", "volume property: shading's ambient coefficient"),
    "categories": ("pyvista", "lookup table"),
    "culling": ("warned", "a volume has no faces to cull (pyvista ignores it too)"),
    "multi_colors": ("refused", "True needs one volume per block; a MultiBlock is merged into "
                                "one mesh, which composites exactly"),
    "blending": ("refused", "'composite' and 'maximum' work; 'additive', 'minimum' and "
                            "'average' are not implemented by the TetVolume mappers"),
    "mapper": ("refused", "the mapper is TetVolume's: pick it with method='raycast' or "
                          "'projection'"),
    "scalar_bar_args": ("pyvista", "the scalar bar"),
    "show_scalar_bar": ("pyvista", "the scalar bar"),
    "annotations": ("pyvista", "lookup table, shown by the scalar bar"),
    "pickable": ("pyvista", "add_actor"),
    "preference": ("pyvista", "point or cell array of that name"),
    "opacity_unit_distance": ("pyvista", "volume property (pyvista's default: VTK's 1.0 for "
                                         "meshes, one cell for images)"),
    "shade": ("pyvista", "volume property: Blinn-Phong with each tet's gradient as the normal, "
                         "under the plotter's lights (point scalars)"),
    "diffuse": ("pyvista", "volume property: shading's diffuse"),
    "specular": ("pyvista", "volume property: shading's specular"),
    "specular_power": ("pyvista", "volume property: shading's specular power"),
    "render": ("pyvista", "renders with our mapper once it is in place"),
    "user_matrix": ("pyvista", "the volume's matrix, which both mappers apply"),
    "log_scale": ("pyvista", "lookup table"),
    "kwargs": ("pyvista", "its aliases rng, colormap, backface_culling; anything else is "
                          "pyvista's TypeError"),
}

_MAPPER_CLASSES = {}
_BLENDING = {"composite", "comp", "maximum", "max", "maximum_intensity", 0, 1}
_CONVENTIONS = ("unstructured_grid", "gpu_ray_cast")


def _pyvista_mapper_class(method):
    """A pyvista volume mapper class around the TetVolume mapper (cached per method).

    pyvista's own volume mappers are ``_BaseVolumeMapper`` mixed into the VTK
    class; the same mix-in gives ours ``lookup_table``, ``scalar_range``,
    ``blend_mode`` and ``dataset``, which the scalar bar and the rest of
    pyvista's plotter expect of ``plotter.mapper``.
    """
    if method in _MAPPER_CLASSES:
        return _MAPPER_CLASSES[method]
    from pyvista.plotting.mapper import _BaseVolumeMapper

    base = mapper_class(method)
    cls = type(base.__name__.replace("vtk", "", 1), (_BaseVolumeMapper, base),
               {"__doc__": f"pyvista volume mapper around tetvolume.{base.__name__}.",
                "__module__": __name__})
    _MAPPER_CLASSES[method] = cls
    return cls


def _bind(plotter, args, kwargs):
    """pyvista's arguments by name (its defaults filled in), as its add_volume binds them."""
    import pyvista

    signature = inspect.signature(pyvista.Plotter.add_volume)
    try:
        bound = signature.bind(plotter, *args, **kwargs)
    except TypeError as e:
        raise TypeError(f"add_volume(): {e}") from None
    bound.apply_defaults()
    named = dict(bound.arguments)
    del named["self"]
    return named, named.pop("kwargs")


def _refuse(named, extra):
    if named["mapper"] is not None:
        raise TypeError(f"mapper={named['mapper']!r}: {PARAMETERS['mapper'][1]}")
    blending = named["blending"]
    if (blending.lower() if isinstance(blending, str) else blending) not in _BLENDING:
        raise ValueError(f"Blending mode {blending!r} is not supported by the TetVolume mappers; "
                         "use 'composite' or 'maximum'")
    if named["multi_colors"]:
        raise ValueError(f"multi_colors=True: {PARAMETERS['multi_colors'][1]}")
    if "scalar" in extra:  # pyvista's own message, before anything else happens
        raise TypeError("`scalar` is an invalid keyword argument for `add_volume`. "
                        "Perhaps you mean `scalars` with an s?")


def _warn_no_effect(named, extra):
    culling = extra.get("backface_culling", named["culling"])
    if culling:
        warnings.warn(f"tetvolume.add_volume: culling={culling!r} has no effect: "
                      f"{PARAMETERS['culling'][1]}", UserWarning, stacklevel=3)
    if named["resolution"] is not None and not isinstance(named["volume"], np.ndarray):
        warnings.warn("tetvolume.add_volume: resolution= only sets the spacing of a numpy volume; "
                      "a dataset keeps its points", UserWarning, stacklevel=3)


def _as_dataset(volume):
    """A pyvista dataset pyvista's add_volume takes (VTK datasets wrapped, MultiBlocks merged)."""
    import pyvista

    from .readers import check_volumetric

    if isinstance(volume, np.ndarray):
        return volume
    try:
        wrapped = pyvista.wrap(volume)
    except Exception:
        wrapped = None
    if isinstance(wrapped, pyvista.MultiBlock):
        wrapped = wrapped.combine()
    if not isinstance(wrapped, pyvista.DataSet):
        raise TypeError(f"tetvolume.add_volume takes a pyvista or VTK dataset or a numpy array, "
                        f"not {type(volume).__name__}")
    if isinstance(wrapped, pyvista.PolyData):
        raise TypeError(f"Type {type(wrapped)} not supported for volume rendering as it is not 3D.")
    check_volumetric(wrapped, "volume")
    return wrapped


def _one_component(volume, named, component):
    """Replace vector scalars by their magnitude or one component (pyvista refuses them)."""
    from pyvista.core.utilities.arrays import get_array

    scalars = named["scalars"]
    if isinstance(volume, np.ndarray):
        return
    if scalars is None:
        values, title = volume.active_scalars, volume.active_scalars_info[1]
    elif isinstance(scalars, str):
        values, title = get_array(volume, scalars, preference=named["preference"]), scalars
    else:
        values, title = np.asarray(scalars), None
    if values is None or values.ndim != 2 or not np.issubdtype(values.dtype, np.number):
        if component is not None:
            raise ValueError(f"component={component}: the scalars have one component")
        return  # pyvista's checks and messages
    if values.shape[1] == 4 and values.dtype == np.uint8:
        raise ValueError("direct RGBA scalars (4 uint8 components) are not supported by the "
                         "TetVolume mappers; pass one array to map through a colormap")
    if component is None:
        mapped = np.linalg.norm(values.astype(float), axis=1)
    elif 0 <= component < values.shape[1]:
        mapped = values[:, component].astype(float)
    else:
        raise ValueError(f"component={component} out of range for {values.shape[1]} components")
    named["scalars"] = mapped
    if title:
        bar = dict(named["scalar_bar_args"] or {})
        bar.setdefault("title", title)
        named["scalar_bar_args"] = bar


def _take_over(plotter, actor, cls, opacity_convention):
    """Give pyvista's volume our mapper, on its mapper's input and scalar selection."""
    from vtkmodules.vtkRenderingVolume import vtkUnstructuredGridVolumeMapper

    theirs = actor.mapper
    ours = cls(theme=plotter._theme)
    ours.SetInputData(theirs.GetInputDataObject(0, 0))
    ours.SetScalarMode(theirs.GetScalarMode())
    ours.SetArrayAccessMode(theirs.GetArrayAccessMode())
    if theirs.GetArrayAccessMode() == 0:  # VTK_GET_ARRAY_BY_ID
        ours.SelectScalarArray(theirs.GetArrayId())
    elif theirs.GetArrayName():
        ours.SelectScalarArray(theirs.GetArrayName())
    ours.SetBlendMode(theirs.GetBlendMode())
    ours.lookup_table = theirs.lookup_table
    ours.scalar_range = theirs.scalar_range
    if opacity_convention is None:  # the convention of the mapper pyvista chose
        unstructured = isinstance(theirs, vtkUnstructuredGridVolumeMapper)
        opacity_convention = "unstructured_grid" if unstructured else "gpu_ray_cast"
    if opacity_convention == "gpu_ray_cast":
        ours.SetOpacityConventionToGPURayCast()
    actor.mapper = ours
    plotter.mapper = ours
    # The scalar bar keeps its mappers to update their ranges (update_scalar_bar_range).
    for mappers in getattr(plotter.scalar_bars, "_scalar_bar_mappers", {}).values():
        mappers[:] = [ours if m is theirs else m for m in mappers]
    theirs.RemoveAllInputs()
    return ours


def add_volume(plotter, *args, method="raycast", opacity_convention=None, component=None,
               **kwargs):
    """``plotter.add_volume(*args, **kwargs)`` rendered by a TetVolume mapper.

    Parameters
    ----------
    plotter : pyvista.Plotter
    *args, **kwargs
        Those of ``pyvista.Plotter.add_volume``, with its meaning (see the
        module docstring and :data:`PARAMETERS` for the few that differ).
    method : str
        'raycast' (``tetvolume.vtkGPUTetraRayCastMapper``) or 'projection'
        (``tetvolume.vtkGPUCellProjectionMapper``).
    opacity_convention : str, optional
        'unstructured_grid' or 'gpu_ray_cast'; by default that of the mapper
        pyvista would have used.
    component : int, optional
        For vector scalars: the component to render (default: the magnitude).

    Returns
    -------
    pyvista.plotting.volume.Volume
        pyvista's volume, in ``plotter.renderer``, with our mapper
        (``actor.mapper``, also ``plotter.mapper``).
    """
    if method not in ("raycast", "projection"):
        raise ValueError(f"method '{method}': one of 'raycast', 'projection'")
    if opacity_convention not in (None, *_CONVENTIONS):
        raise ValueError(f"opacity_convention '{opacity_convention}': 'unstructured_grid' or "
                         "'gpu_ray_cast'")
    cls = _pyvista_mapper_class(method)
    named, extra = _bind(plotter, args, kwargs)
    _refuse(named, extra)
    named["volume"] = _as_dataset(named["volume"])
    _one_component(named["volume"], named, component)
    _warn_no_effect(named, extra)

    render = named["render"]
    if render is None:  # pyvista's rule: only once the plotter has been shown
        render = not plotter._first_time
    named["render"] = False  # pyvista's mapper never draws
    previous = plotter.mapper
    actor = plotter.add_volume(**named, **extra)
    try:
        _take_over(plotter, actor, cls, opacity_convention)
    except BaseException:
        plotter.remove_actor(actor, render=False)
        plotter.mapper = previous
        raise
    if render:
        plotter.render()
    return actor


def add_volume_clip_plane(plotter, volume, normal="x", invert=False, widget_color=None,
                          value=0.0, assign_to_axis=None, tubing=False, origin_translation=True,
                          outline_translation=False, implicit=True, normal_rotation=True,
                          interaction_event="end", origin=None, outline_opacity=None, **kwargs):
    """``pyvista.Plotter.add_volume_clip_plane`` for meshes: a plane widget clips the volume.

    The same arguments as pyvista's (0.46.5), which offers it for ImageData
    only: ``volume`` is a mesh (given with ``kwargs`` to :func:`add_volume`,
    ``method=`` included) or a volume that :func:`add_volume` returned.  The
    widget's plane becomes a clipping plane of the TetVolume mapper, which
    cuts every ray exactly there: the volume is kept on the side the normal
    points to, or on the other with ``invert=True``, shifted by ``value``
    along the normal (pyvista accepts both and ignores them).  Moving the
    widget moves the plane at ``interaction_event``; more planes (up to 6)
    come from more calls.

    Returns
    -------
    vtkImplicitPlaneWidget or vtkPlaneWidget
        The widget (``implicit`` picks which), as pyvista returns it.
    """
    import pyvista
    from vtkmodules.vtkCommonDataModel import vtkPlane

    from .vtkRenderingTetVolume import vtkTetVolumeMapper

    if not isinstance(volume, pyvista.plotting.volume.Volume):
        volume = add_volume(plotter, volume, **kwargs)
    elif kwargs:
        raise TypeError(f"unexpected keyword arguments for an existing volume: "
                        f"{', '.join(sorted(kwargs))}")
    if not isinstance(volume.mapper, vtkTetVolumeMapper):
        raise TypeError("the volume has no TetVolume mapper: give the mesh, or a volume from "
                        "tetvolume.add_volume (pyvista's own add_volume_clip_plane clips "
                        "ImageData volumes)")
    plane = vtkPlane()
    sign = -1.0 if invert else 1.0

    def callback(widget_normal, widget_origin):
        n = np.asarray(widget_normal, dtype=float) * sign
        plane.SetNormal(*n)
        length = np.linalg.norm(n)
        shift = n / length * value if length > 0 else 0.0
        plane.SetOrigin(*(np.asarray(widget_origin, dtype=float) + shift))

    widget = plotter.add_plane_widget(
        callback=callback, bounds=volume.bounds, factor=1.25, normal=normal, color=widget_color,
        tubing=tubing, assign_to_axis=assign_to_axis, origin_translation=origin_translation,
        outline_translation=outline_translation, implicit=implicit, origin=origin,
        normal_rotation=normal_rotation, interaction_event=interaction_event,
        outline_opacity=outline_opacity)
    volume.mapper.AddClippingPlane(plane)
    return widget


__all__ = ["add_volume", "add_volume_clip_plane", "PARAMETERS"]
