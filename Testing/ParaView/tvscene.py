"""The scenes of the ParaView tests, shared by pvbatch (ParaView's VTK 9.2)
and the exact reference (our VTK 9.1 build): no VTK imports here.

The transfer function and the cameras are the module's test scenes
(Module/tetvolume/bench/scenes.py, TetVolumeTestUtilities.cxx), in absolute values
computed from the mesh's bounds and scalar range.
"""
import math

COLOR_NODES = [(0.0, 0.05, 0.15, 0.6), (0.25, 0.0, 0.7, 0.9), (0.5, 0.2, 0.85, 0.2),
               (0.75, 1.0, 0.85, 0.1), (1.0, 0.9, 0.1, 0.05)]
OPACITY_NODES = [(0.0, 0.0), (0.12, 0.0), (0.2, 0.5), (0.28, 0.0), (0.42, 0.02), (0.55, 0.7),
                 (0.62, 0.05), (0.8, 0.1), (0.88, 0.9), (0.95, 0.3), (1.0, 0.4)]
UNIT_DISTANCE_FRACTION = 0.1

MAPPERS = {"raycast": "TetVolume ray cast", "cellproj": "TetVolume cell projection"}


def transfer_function(scalar_range, length):
    lo, hi = scalar_range
    span = hi - lo if hi > lo else 1.0
    return dict(color=[(lo + f * span, r, g, b) for f, r, g, b in COLOR_NODES],
                opacity=[(lo + f * span, a) for f, a in OPACITY_NODES],
                unit_distance=UNIT_DISTANCE_FRACTION * length)


def camera(bounds, kind):
    """Position, focal point, view up, view angle, parallel flag and scale.
    The clipping range is ParaView's own (reset at each render from the
    bounds); the pvbatch script reports it and the reference uses it.
    "closeup" and "inside" put the eye inside the bounds (inside the mesh
    for LOX post and Blunt Fin), so the near plane cuts the mesh."""
    c = [0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
         0.5 * (bounds[4] + bounds[5])]
    length = math.sqrt(sum((bounds[2 * i + 1] - bounds[2 * i]) ** 2 for i in range(3)))
    radius = 0.5 * length
    d = [1.0, 0.55, 0.8]
    n = math.sqrt(sum(x * x for x in d))
    d = [x / n for x in d]
    dist = {"closeup": 0.35, "inside": 0.12}.get(kind, 2.4) * radius
    cam = dict(position=[c[i] + dist * d[i] for i in range(3)], focal_point=c,
               view_up=[0.0, 0.0, 1.0], view_angle=70.0 if kind == "inside" else 30.0,
               parallel=kind == "parallel", parallel_scale=0.75 * radius)
    return cam
