"""What the benchmark renders: the datasets, their transfer function, the
cameras, and the scenes left out of a normal run.

The datasets are loaded, the property built and the cameras placed as
``Testing/Cxx/TetVolumeTestUtilities.cxx`` does (``LoadDataset``,
``MakeProperty``, ``SetCamera``), so the benchmark's images are the tests'.
"""

import math
import os
from collections import OrderedDict

from ..errors import InputError

#: The datasets: files under the data folder, and the point array rendered.
DATASETS = OrderedDict([
    ("lox", dict(title="LOX post", format="plot3d",
                 files=["lox-post/postxyz.bin", "lox-post/postq.bin"], function=153,
                 array="VelocityMagnitude",
                 scalars="VelocityMagnitude (PLOT3D function 153), block 0, "
                         "vtkDataSetTriangleFilter TetrahedraOnlyOn")),
    ("bluntfin", dict(title="Blunt Fin", format="plot3d",
                      files=["blunt-fin/bluntfinxyz.bin", "blunt-fin/bluntfinq.bin"],
                      function=100, array="Density",
                      scalars="Density (PLOT3D function 100), block 0, "
                              "vtkDataSetTriangleFilter TetrahedraOnlyOn")),
    ("spx", dict(title="SPX", format="legacy", files=["spx/spx.vtk"], array="scalars",
                 scalars="scalars")),
    ("post", dict(title="post.vtk", format="legacy", files=["small/post.vtk"],
                  array="Pressure", scalars="Pressure")),
    ("tetra", dict(title="tetraMesh.vtk", format="legacy", files=["small/tetraMesh.vtk"],
                   array="scalars", scalars="scalars")),
    ("torus", dict(title="torus.vtu", format="xml", files=["generated/torus.vtu"],
                   array="field", scalars="field")),
])

QUICK_DATASETS = ["post", "tetra"]

#: Tet counts, so that the skip rules apply before anything is loaded.
KNOWN_TETS = dict(lox=513375, bluntfin=187395, spx=12936, post=8750, tetra=160, torus=5683)

# The transfer function of the C++ tests (MakeProperty): node positions are
# fractions of the dataset's scalar range.  A five-node colour map, and three
# opacity peaks whose interior nodes are not colour nodes.  Scalar opacity
# unit distance: the bounding-box diagonal / 10.  No shading, linear
# interpolation.
_TEST_COLOR_NODES = [  # (fraction, r, g, b)
    (0.0, 0.05, 0.15, 0.6), (0.25, 0.0, 0.7, 0.9), (0.5, 0.2, 0.85, 0.2),
    (0.75, 1.0, 0.85, 0.1), (1.0, 0.9, 0.1, 0.05)]
_TEST_OPACITY_NODES = [  # (fraction, opacity)
    (0.0, 0.0), (0.12, 0.0), (0.2, 0.5), (0.28, 0.0), (0.42, 0.02), (0.55, 0.7),
    (0.62, 0.05), (0.8, 0.1), (0.88, 0.9), (0.95, 0.3), (1.0, 0.4)]

#: One fixed transfer function per dataset (the tests' choice for all of them).
TRANSFER_FUNCTIONS = OrderedDict(
    (name, dict(color=_TEST_COLOR_NODES, opacity=_TEST_OPACITY_NODES,
                unit_distance_fraction_of_diagonal=0.1))
    for name in DATASETS)

#: The cameras of SetCamera().
CAMERAS = OrderedDict([
    ("oblique", "perspective, 30 deg view angle, from direction (1, 0.55, 0.8) at 2.4 bounding "
                "radii, the whole mesh in view"),
    ("parallel", "parallel projection from the same direction, parallel scale 0.75 radius"),
    ("closeup", "perspective from 0.35 radius off the centre (inside the bounds), near plane at "
                "0.05 radius: the near plane cuts the mesh"),
])

#: Scenes not run unless --no-skip, because a full run must stay within about
#: 25 minutes on a 2-core machine with Mesa llvmpipe.  In trial runs there
#: ZSweep took about 150-190 s per 512x512 frame on LOX post and about 57 s on
#: Blunt Fin; both CPU mappers scale with the pixel count.
SKIP_RULES = [
    dict(mapper="vtk-zsweep", min_size=513,
         reason="skipped: ZSweep (CPU) runs at 512x512 and below only, to keep the run "
                "short; --no-skip runs it"),
    dict(mapper="vtk-bunyk", min_size=513,
         reason="skipped: Bunyk (CPU) runs at 512x512 and below only, to keep the run "
                "short; --no-skip runs it"),
    dict(mapper="vtk-zsweep", min_tets=100000,
         reason="skipped: ZSweep (CPU) takes minutes per frame on meshes of over 100,000 tets "
                "(about 150-190 s per 512x512 frame on LOX post in a trial on this machine); "
                "--no-skip runs it"),
]


def scene_id(dataset, size, camera):
    return "%s-%d-%s" % (dataset, size, camera)


def skip_reason(mapper, dataset, size, no_skip=False):
    """Why SKIP_RULES leaves this mapper out of this scene, or None."""
    if no_skip:
        return None
    for rule in SKIP_RULES:
        if rule["mapper"] != mapper:
            continue
        if "min_size" in rule and size >= rule["min_size"]:
            return rule["reason"]
        if "min_tets" in rule and KNOWN_TETS.get(dataset, 0) >= rule["min_tets"]:
            return rule["reason"]
    return None


def dataset_files(data_dir, name):
    """The files of dataset `name`; InputError for a missing one."""
    paths = [os.path.join(data_dir, f) for f in DATASETS[name]["files"]]
    for p in paths:
        if not os.path.isfile(p):
            raise InputError("dataset %s: %s not found in the data folder %s"
                             % (name, p, data_dir))
    return paths


def load_dataset(data_dir, name):
    """Dataset `name` as a tets-only vtkUnstructuredGrid with its array active."""
    from .. import readers
    from ..render import split_to_tets
    info = DATASETS[name]
    data = split_to_tets(readers.read_dataset(*dataset_files(data_dir, name),
                                              function=info.get("function", 153)))
    pd = data.GetPointData()
    if data.GetNumberOfCells() == 0 or pd.GetArray(info["array"]) is None:
        raise InputError("dataset %s: no cells or no point array %s" % (name, info["array"]))
    pd.SetActiveScalars(info["array"])
    return data


def make_property(data, name):
    """The fixed vtkVolumeProperty of dataset `name` (TRANSFER_FUNCTIONS)."""
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
    from vtkmodules.vtkRenderingCore import vtkColorTransferFunction, vtkVolumeProperty
    tf = TRANSFER_FUNCTIONS[name]
    lo, hi = data.GetPointData().GetScalars().GetRange()
    span = hi - lo if hi > lo else 1.0
    color = vtkColorTransferFunction()
    for f, r, g, b in tf["color"]:
        color.AddRGBPoint(lo + f * span, r, g, b)
    opacity = vtkPiecewiseFunction()
    for f, a in tf["opacity"]:
        opacity.AddPoint(lo + f * span, a)
    prop = vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(tf["unit_distance_fraction_of_diagonal"] * data.GetLength())
    prop.ShadeOff()
    prop.SetInterpolationTypeToLinear()
    return prop


def set_camera(camera, data, kind):
    """Place a vtkCamera for the camera `kind` (a key of CAMERAS)."""
    b = data.GetBounds()
    c = [0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])]
    radius = 0.5 * data.GetLength()
    d = [1.0, 0.55, 0.8]
    n = math.sqrt(sum(x * x for x in d))
    d = [x / n for x in d]
    camera.SetFocalPoint(c)
    camera.SetViewUp(0, 0, 1)
    camera.SetViewAngle(30.0)
    dist = 0.35 * radius if kind == "closeup" else 2.4 * radius
    camera.SetParallelProjection(kind == "parallel")
    camera.SetPosition(c[0] + dist * d[0], c[1] + dist * d[1], c[2] + dist * d[2])
    camera.SetParallelScale(0.75 * radius)
    if kind == "closeup":
        camera.SetClippingRange(0.05 * radius, dist + 1.1 * radius)
    else:
        camera.SetClippingRange(dist - 1.05 * radius, dist + 1.05 * radius)
