"""Render a mesh with the TetVolume plugin in pvbatch / pvpython.

pvbatch pv_render.py --plugin TetVolume.so --mesh mesh.vtu --scalars NAME
    --mapper raycast --cameras oblique,parallel --size 128 --out DIR
    [--connect HOST:PORT]

Writes DIR/<mapper>-<camera>.png and DIR/<mapper>-<camera>.json (the camera
as ParaView used it, clipping range included, for the reference), and
DIR/pieces.json (cells per rank after ParaView's redistribution).
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tvscene  # noqa: E402
import pv_scene  # noqa: E402

from paraview import servermanager  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--plugin", required=True)
    ap.add_argument("--mesh", required=True)
    ap.add_argument("--scalars", required=True)
    ap.add_argument("--association", default="POINTS")
    ap.add_argument("--mapper", default="raycast", choices=sorted(tvscene.MAPPERS))
    ap.add_argument("--cameras", default="oblique")
    ap.add_argument("--size", type=int, default=128)
    ap.add_argument("--opacity-threshold", type=float, default=1.0)
    ap.add_argument("--blend", default="Composite")
    ap.add_argument("--out", required=True)
    ap.add_argument("--connect", default="")
    ap.add_argument("--shade", action="store_true", help="the volume property's Shade on")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)

    if args.connect:
        host, port = args.connect.rsplit(":", 1)
        Connect(host, int(port))
    # remote=True loads it where the data is rendered (the server when
    # connected, every rank of pvbatch), and on the client too.
    LoadPlugin(args.plugin, remote=bool(args.connect), ns=globals())
    if args.connect:
        LoadPlugin(args.plugin, remote=False, ns=globals())

    reader, bounds, tf = pv_scene.load(args.mesh, args.scalars, args.association)
    view = pv_scene.view(args.size)
    disp = pv_scene.show(reader, view, args.scalars, tf, args.mapper, args.association)
    disp.TetVolumeOpacityThreshold = args.opacity_threshold
    disp.TetVolumeBlendMode = args.blend
    if args.shade:
        disp.TetVolumeShade = 1
        disp.TetVolumeSpecular = 0.5

    for kind in args.cameras.split(","):
        cam = tvscene.camera(bounds, kind)
        pv_scene.set_camera(view, cam)
        Render(view)
        stem = os.path.join(args.out, "%s-%s" % (args.mapper, kind))
        SaveScreenshot(stem + ".png", view, ImageResolution=[args.size, args.size],
                       TransparentBackground=0)
        vcam = view.GetActiveCamera()
        cam["clipping_range"] = list(vcam.GetClippingRange())
        cam["position"] = list(vcam.GetPosition())
        cam["focal_point"] = list(vcam.GetFocalPoint())
        cam["view_up"] = list(vcam.GetViewUp())
        cam.update(size=args.size, transfer_function=tf, scalars=args.scalars,
                   association=args.association, blend=args.blend)
        with open(stem + ".json", "w") as f:
            json.dump(cam, f, indent=1)
    # Rank 0's piece, as its mapper got it (pvbatch runs the script there).
    rep = None if args.connect else disp.GetClientSideObject().GetActiveRepresentation()
    piece = rep.GetActiveVolumeMapper().GetInputDataObject(0, 0) if rep else None
    if piece is not None:
        from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
        types = {}
        for c in range(piece.GetNumberOfCells()):
            t = piece.GetCellType(c)
            types[t] = types.get(t, 0) + 1
        ghosts = piece.GetCellData().GetArray("vtkGhostType")
        print("pv_render: rank 0 piece: %d cells, types %s, ghost array %s, bounds %s"
              % (piece.GetNumberOfCells(), types, ghosts is not None, piece.GetBounds()))
    print("pv_render: wrote %s" % args.out)


if __name__ == "__main__":
    main()
