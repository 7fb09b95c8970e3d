"""The mappers TetVolume renders and compares with, under one set of names.

``tetvolume render --method NAME``, :func:`tetvolume.add_volume` and
``tetvolume bench --mappers NAME,...`` all name mappers by this registry:

========================  ====================================================
``raycast``               ``tetvolume.vtkGPUTetraRayCastMapper``
``projection``            ``tetvolume.vtkGPUCellProjectionMapper`` (its MPVONC sort)
``vtk-pt``                VTK's ``vtkProjectedTetrahedraMapper`` (default
                          ``vtkCellCenterDepthSort``)
``vtk-pt-mpvonc``         ``vtkProjectedTetrahedraMapper`` with our
                          ``vtkMPVONCVisibilitySort`` (bench only)
``vtk-zsweep``            VTK's ``vtkUnstructuredGridVolumeZSweepMapper``
``vtk-bunyk``             VTK's ``vtkUnstructuredGridVolumeRayCastMapper``
                          (bench only)
========================  ====================================================

:func:`mapper_class` gives the class (what ``render`` instantiates, with
VTK's defaults); :func:`new_mapper` a mapper set up as the benchmark
measures it (the sort of ``vtk-pt-mpvonc``; partial pre-integration and full
resolution for the two CPU mappers).  VTK is imported on first use, so the
benchmark's parent process can read the table without it.
"""

from collections import OrderedDict, namedtuple

from .errors import InputError

Mapper = namedtuple("Mapper", "name title classes ours cpu render")
Mapper.__doc__ = """One registry entry.

name: the one name everything uses; title: for tables; classes: what is
rendered, in words; ours: a TetVolume mapper (it reports GPU bytes, uploads,
statistics); cpu: renders on the CPU (seconds per frame on large meshes);
render: offered by ``tetvolume render --method``."""

MAPPERS = OrderedDict((m.name, m) for m in (
    Mapper("raycast", "TetVolume ray cast", "tetvolume.vtkGPUTetraRayCastMapper",
           ours=True, cpu=False, render=True),
    Mapper("projection", "TetVolume cell projection + MPVONC",
           "tetvolume.vtkGPUCellProjectionMapper (default vtkMPVONCVisibilitySort)",
           ours=True, cpu=False, render=True),
    Mapper("vtk-pt", "VTK PT (cell-centre sort)",
           "vtkProjectedTetrahedraMapper + default vtkCellCenterDepthSort",
           ours=False, cpu=False, render=True),
    Mapper("vtk-pt-mpvonc", "VTK PT + MPVONC",
           "vtkProjectedTetrahedraMapper + tetvolume.vtkMPVONCVisibilitySort",
           ours=False, cpu=False, render=False),
    Mapper("vtk-zsweep", "VTK ZSweep",
           "vtkUnstructuredGridVolumeZSweepMapper + vtkUnstructuredGridPartialPreIntegration",
           ours=False, cpu=True, render=True),
    Mapper("vtk-bunyk", "VTK Bunyk ray cast",
           "vtkUnstructuredGridVolumeRayCastMapper + vtkUnstructuredGridPartialPreIntegration",
           ours=False, cpu=True, render=False),
))

#: The names ``tetvolume render --method`` takes.
RENDER_METHODS = tuple(name for name, m in MAPPERS.items() if m.render)

#: Names the benchmark's command line took before the registry (still accepted there).
OLD_BENCH_NAMES = {"cellproj": "projection", "zsweep": "vtk-zsweep", "bunyk": "vtk-bunyk"}


def _check(name):
    if name not in MAPPERS:
        raise InputError(f"unknown mapper '{name}' (one of {', '.join(MAPPERS)})")


def mapper_class(name):
    """The VTK class of the mapper ``name``."""
    _check(name)
    if name == "raycast":
        from .vtkRenderingTetVolume import vtkGPUTetraRayCastMapper
        return vtkGPUTetraRayCastMapper
    if name == "projection":
        from .vtkRenderingTetVolume import vtkGPUCellProjectionMapper
        return vtkGPUCellProjectionMapper
    from vtkmodules import vtkRenderingVolume as rv
    if name in ("vtk-pt", "vtk-pt-mpvonc"):
        return rv.vtkProjectedTetrahedraMapper
    if name == "vtk-zsweep":
        return rv.vtkUnstructuredGridVolumeZSweepMapper
    return rv.vtkUnstructuredGridVolumeRayCastMapper


def new_mapper(name):
    """A fresh mapper set up as the benchmark measures it; returns (mapper, its
    visibility sort or None)."""
    mapper = mapper_class(name)()
    if name == "projection":
        return mapper, mapper.GetMPVONCVisibilitySort()
    if name == "vtk-pt":
        return mapper, mapper.GetVisibilitySort()
    if name == "vtk-pt-mpvonc":
        from .vtkRenderingTetVolume import vtkMPVONCVisibilitySort
        sort = vtkMPVONCVisibilitySort()
        mapper.SetVisibilitySort(sort)
        return mapper, sort
    if MAPPERS[name].cpu:
        from vtkmodules.vtkRenderingVolume import vtkUnstructuredGridPartialPreIntegration
        mapper.SetRayIntegrator(vtkUnstructuredGridPartialPreIntegration())
        # Full resolution every frame: no image-sample-distance adjustment
        # towards an allocated render time.
        mapper.AutoAdjustSampleDistancesOff()
        mapper.SetImageSampleDistance(1.0)
    return mapper, None
