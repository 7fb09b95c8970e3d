"""TetVolume: GPU volume rendering of tetrahedral meshes for VTK.

The wrapped C++ classes (vtkGPUTetraRayCastMapper, ...) plus a pure-Python
layer: pyvista helpers and the ``tetvolume`` command line.

- ``tetvolume.add_volume(plotter, mesh, ...)``: ``pyvista.Plotter.add_volume``
  with a TetVolume mapper (see :mod:`tetvolume.plotting`);
  ``tetvolume.add_volume_clip_plane(plotter, mesh, ...)``: a plane widget
  that clips it.
- :mod:`tetvolume.readers`: .vtu, legacy .vtk, PLOT3D and Exodus readers.
- :mod:`tetvolume.render`: headless rendering with any of the four mappers.
- :mod:`tetvolume.images`: image comparison (PSNR, RMSE, max error) and I/O.
- :mod:`tetvolume.tetrahedralize`: closed surface to tet mesh with TetGen.
- :mod:`tetvolume.cli`: the ``tetvolume`` command (``python -m tetvolume``).

The submodules (and pyvista, which :func:`add_volume` needs) are imported on
first use, so ``import tetvolume`` stays as quick as the wrapped module.
"""

# The OpenGL back end must be registered before any mapper renders.
from vtkmodules import vtkRenderingOpenGL2 as _vtkRenderingOpenGL2  # noqa: F401
from vtkmodules import vtkRenderingVolumeOpenGL2 as _vtkRenderingVolumeOpenGL2  # noqa: F401

from .vtkRenderingTetVolume import *  # noqa: F401,F403

# Without an X display the module's factory gives vtkTetHeadlessRenderWindow;
# pyvista knows headless VTK only by class names with EGL or OSOpenGL in them
# and would warn "not running an xserver" on every off-screen plotter.
import os as _os
import sys as _sys

if _sys.platform.startswith("linux") and not _os.environ.get("DISPLAY"):
    _os.environ.setdefault("ALLOW_PLOTTING", "true")

__version__ = "0.1.0"

_SUBMODULES = ("cli", "errors", "images", "readers", "render", "tetrahedralize", "transfer",
               "demo")


from .plotting import add_volume, add_volume_clip_plane  # noqa: E402,F401  (pyvista: on first call)


def __getattr__(name):
    if name in _SUBMODULES:
        import importlib

        return importlib.import_module(f"{__name__}.{name}")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
