"""Headless rendering with any of the four unstructured-grid volume mappers.

Used by ``tetvolume render`` and ``tetvolume demo``; usable from Python too::

    from tetvolume import readers, render
    data = readers.read_dataset("Data/spx/spx.vtk")
    scene = render.OffscreenScene(data, method="raycast", size=(400, 400))
    scene.render()
    rgb = scene.read_rgb()            # (h, w, 3) uint8, top row first

Methods (named as everywhere, see :mod:`tetvolume.mappers`):

- ``raycast``: ``tetvolume.vtkGPUTetraRayCastMapper``
- ``projection``: ``tetvolume.vtkGPUCellProjectionMapper``
- ``vtk-pt``: VTK's ``vtkProjectedTetrahedraMapper``
- ``vtk-zsweep``: VTK's ``vtkUnstructuredGridVolumeZSweepMapper``

``render`` draws them with VTK's defaults; the benchmark's set-up of the
same mappers is :func:`tetvolume.mappers.new_mapper`.

VTK's two need a ``vtkUnstructuredGrid`` of tetrahedra only, so their input is
split first with ``vtkDataSetTriangleFilter`` (``TetrahedraOnlyOn``); the
TetVolume mappers take any ``vtkDataSet`` and split it themselves.

The render window asks for no multisampling, so that every mapper's picture
is its own integral, comparable pixel by pixel (the TetVolume mappers draw
the same picture into a multisampled window).
"""

import time

import numpy as np

# The OpenGL implementations of VTK's (and so of VTK's volume) mappers.
from vtkmodules import vtkRenderingOpenGL2 as _gl2  # noqa: F401
from vtkmodules import vtkRenderingVolumeOpenGL2 as _vgl2  # noqa: F401
from vtkmodules.vtkCommonCore import vtkFloatArray, vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid
from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow, vtkVolume

from . import vtkRenderingTetVolume as _wrapped
from .errors import InputError
from .mappers import RENDER_METHODS as METHODS
from .mappers import mapper_class as _registry_class


def mapper_class(method):
    """The mapper class of a ``render`` method (a name of :data:`METHODS`)."""
    if method not in METHODS:
        raise InputError(f"unknown method '{method}' (one of {', '.join(METHODS)})")
    return _registry_class(method)


def is_tetvolume_mapper(mapper):
    return isinstance(mapper, _wrapped.vtkTetVolumeMapper)


def tets_only(data):
    """True for a vtkUnstructuredGrid made of tetrahedra only."""
    if not isinstance(data, vtkUnstructuredGrid):
        return False
    from vtkmodules.vtkCommonDataModel import VTK_TETRA, vtkCellTypes

    types = vtkCellTypes()
    data.GetCellTypes(types)
    return types.GetNumberOfTypes() == 1 and types.GetCellType(0) == VTK_TETRA


def split_to_tets(data, progress=None):
    """``vtkDataSetTriangleFilter`` (tetrahedra only) unless the input already is all tets."""
    if tets_only(data):
        return data
    from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter

    split = vtkDataSetTriangleFilter()
    split.SetInputData(data)
    split.TetrahedraOnlyOn()
    if progress is not None:
        progress.watch(split, "splitting into tetrahedra")
    split.Update()
    out = split.GetOutput()
    copy = vtkUnstructuredGrid()
    copy.ShallowCopy(out)
    return copy


def with_scalar_magnitude(data, association, name):
    """For a multi-component array: a shallow copy of data with its magnitude as ``name_magnitude``.

    Returns (data, name) with the name to render.
    """
    attrs = data.GetPointData() if association == "point" else data.GetCellData()
    array = attrs.GetArray(name)
    if array is None or array.GetNumberOfComponents() == 1:
        return data, name
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

    values = vtk_to_numpy(array).reshape(array.GetNumberOfTuples(), -1).astype(np.float64)
    mag = np.linalg.norm(values, axis=1)
    copy = data.NewInstance()
    copy.ShallowCopy(data)
    vtk_mag = numpy_to_vtk(mag, deep=True)
    new_name = f"{name}_magnitude"
    vtk_mag.SetName(new_name)
    (copy.GetPointData() if association == "point" else copy.GetCellData()).AddArray(vtk_mag)
    return copy, new_name


def scalar_values(data, association, name):
    from vtkmodules.util.numpy_support import vtk_to_numpy

    attrs = data.GetPointData() if association == "point" else data.GetCellData()
    return vtk_to_numpy(attrs.GetArray(name))


def select_mapper_scalars(mapper, association, name):
    mapper.SelectScalarArray(name)
    if association == "point":
        mapper.SetScalarModeToUsePointFieldData()
    else:
        mapper.SetScalarModeToUseCellFieldData()


class OffscreenScene:
    """One dataset, one mapper, one offscreen render window.

    Parameters
    ----------
    data : vtkDataSet
        What to render (for ``vtk-pt``/``vtk-zsweep`` it is split into tets).
    method : str
        One of :data:`METHODS`.
    prop : vtkVolumeProperty
        The transfer function.
    association, scalars : str
        Which array ('point' or 'cell', name) to render.
    size : (int, int)
    background : (float, float, float)
    blending : 'composite' or 'maximum'
    lights : 'headlight' (the renderer's own) or 'kit' (vtkLightKit), for shading
    """

    def __init__(self, data, method, prop, association, scalars, size=(512, 512),
                 background=(0.0, 0.0, 0.0), blending="composite", lights="headlight",
                 progress=None):
        self.method = method
        cls = mapper_class(method)
        self.mapper = cls()
        if not is_tetvolume_mapper(self.mapper):
            data = split_to_tets(data, progress)
        self.data = data
        self.mapper.SetInputData(data)
        select_mapper_scalars(self.mapper, association, scalars)
        if blending == "maximum":
            self.mapper.SetBlendModeToMaximumIntensity()
        elif blending == "composite":
            self.mapper.SetBlendModeToComposite()
        else:
            raise InputError(f"blending '{blending}': TetVolume renders 'composite' or 'maximum'")

        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetMultiSamples(0)
        self.window.SetAlphaBitPlanes(1)
        self.window.SetSize(int(size[0]), int(size[1]))
        self.renderer = vtkRenderer()
        self.renderer.SetBackground(*background)
        if lights == "kit":
            from vtkmodules.vtkRenderingCore import vtkLightKit
            vtkLightKit().AddLightsToRenderer(self.renderer)
        elif lights != "headlight":
            raise InputError(f"lights '{lights}': 'headlight' or 'kit'")
        self.window.AddRenderer(self.renderer)
        self.volume = vtkVolume()
        self.volume.SetMapper(self.mapper)
        self.volume.SetProperty(prop)
        self.renderer.AddVolume(self.volume)
        self.renderer.ResetCamera()

    def set_clip_planes(self, planes):
        """Clipping planes, each (ox, oy, oz, nx, ny, nz): kept where the normal points."""
        from vtkmodules.vtkCommonDataModel import vtkPlane

        self.mapper.RemoveAllClippingPlanes()
        for p in planes:
            plane = vtkPlane()
            plane.SetOrigin(*p[:3])
            plane.SetNormal(*p[3:])
            self.mapper.AddClippingPlane(plane)

    # -- camera ------------------------------------------------------------
    def set_view(self, azimuth=0.0, elevation=0.0, zoom=1.0, parallel=False, roll=0.0):
        """Reset the camera to the data, then turn it (degrees) and zoom."""
        cam = self.renderer.GetActiveCamera()
        cam.SetParallelProjection(bool(parallel))
        self.renderer.ResetCamera()
        cam.Azimuth(azimuth)
        cam.Elevation(elevation)
        cam.OrthogonalizeViewUp()
        if roll:
            cam.Roll(roll)
        cam.Zoom(zoom)
        self.renderer.ResetCameraClippingRange()

    # -- rendering ----------------------------------------------------------
    def render(self):
        """Render one frame and wait for the GPU; returns the wall time in milliseconds."""
        start = time.perf_counter()
        self.window.Render()
        self.window.WaitForCompletion()
        return 1000.0 * (time.perf_counter() - start)

    def input_error(self):
        """What the TetVolume mapper said about its input ('' if it rendered)."""
        if is_tetvolume_mapper(self.mapper):
            return self.mapper.GetLastInputError() or ""
        return ""

    def number_of_tets(self):
        """Tets after tetrahedralization (after a render)."""
        if is_tetvolume_mapper(self.mapper):
            return int(self.mapper.GetMesh().GetNumberOfTets())
        return int(self.data.GetNumberOfCells())

    def gpu_bytes_per_tet(self):
        if is_tetvolume_mapper(self.mapper):
            return float(self.mapper.GetGPUBytesPerTet())
        return None

    def read_rgb(self):
        """The last frame as (h, w, 3) uint8, top row first."""
        w, h = self.window.GetSize()
        arr = vtkUnsignedCharArray()
        self.window.GetPixelData(0, 0, w - 1, h - 1, 0, arr, 0)
        from vtkmodules.util.numpy_support import vtk_to_numpy

        img = vtk_to_numpy(arr).reshape(h, w, 3)
        return np.ascontiguousarray(img[::-1])

    def read_rgba_float(self):
        """The last frame's framebuffer as (h, w, 4) float32, top row first."""
        w, h = self.window.GetSize()
        arr = vtkFloatArray()
        self.window.GetRGBAPixelData(0, 0, w - 1, h - 1, 0, arr, 0)
        from vtkmodules.util.numpy_support import vtk_to_numpy

        img = vtk_to_numpy(arr).reshape(h, w, 4)
        return np.ascontiguousarray(img[::-1]).astype(np.float32)

    def render_premultiplied_rgba(self):
        """The volume alone as premultiplied float RGBA, (h, w, 4), top row first.

        Two frames with the same camera: over black (which gives the
        premultiplied colour C directly) and over white (C + (1 - a)), so
        a = 1 - (white - black), averaged over the three channels.  This
        needs nothing of the mapper's alpha output and works for all four
        mappers; the values carry the 8-bit framebuffer's precision (1/255).
        The renderer's background is put back afterwards.
        """
        background = self.renderer.GetBackground()
        try:
            self.renderer.SetBackground(0.0, 0.0, 0.0)
            self.render()
            black = self.read_rgba_float()[..., :3]
            self.renderer.SetBackground(1.0, 1.0, 1.0)
            self.render()
            white = self.read_rgba_float()[..., :3]
        finally:
            self.renderer.SetBackground(*background)
        alpha = np.clip(1.0 - (white - black).mean(axis=2), 0.0, 1.0)
        rgb = np.minimum(black, alpha[..., None])  # premultiplied: colour <= alpha
        return np.dstack([rgb, alpha]).astype(np.float32)

    def close(self):
        self.renderer.RemoveVolume(self.volume)
        self.mapper.ReleaseGraphicsResources(self.window)
        self.window.Finalize()
