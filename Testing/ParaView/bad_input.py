"""Bad input for the TetVolume representation in pvbatch (any rank count).

pvbatch bad_input.py --plugin TetVolume.so --case NAME --mesh mesh.vtu --out DIR
python bad_input.py --list     the cases and the message each must give
                               ("" : none, and no error at all)
Prints "bad_input: done" when the case rendered to the end.
"""
import argparse
import json
import os
import sys

CASES = {
    # Triangles only: nothing 3D to render (said once per mapper and rank).
    "surface": "the input has no valid 3D cells",
    # No cells at all (a threshold that keeps none): every piece empty.
    # (A mesh of a few cells on 2 ranks crashes ParaView 5.11 itself, in
    # vtkDIYKdTreeUtilities::GenerateCuts, with its own Volume
    # representation too, so that case is not here.)
    "empty": "",
    # Tets and wedges (post.vtu clipped by a plane): split into tets.
    "mixed": "",
    # An array that is not in the data: renders nothing; ParaView warns
    # that it has no range (no message from the mappers: see the report).
    "noarray": "",
    # Cell scalars.
    "cellscalars": "",
}


def main():
    if "--list" in sys.argv:
        print(json.dumps(CASES))
        return
    from paraview.simple import (ColorBy, CreateView, Delete, GetColorTransferFunction,
                                 LoadPlugin, MergeBlocks, PointDatatoCellData, Render,
                                 SaveScreenshot, Show, Sphere, Wavelet, Tetrahedralize,
                                 Threshold, XMLUnstructuredGridReader, Clip)
    ap = argparse.ArgumentParser()
    ap.add_argument("--plugin", required=True)
    ap.add_argument("--case", required=True, choices=sorted(CASES))
    ap.add_argument("--mesh", required=True)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    LoadPlugin(args.plugin, remote=False, ns=globals())

    array = ("POINTS", "RTData")
    if args.case == "surface":
        src = MergeBlocks(Input=Sphere())
        array = ("POINTS", "Normals")
    elif args.case == "empty":
        src = Threshold(Input=XMLUnstructuredGridReader(FileName=[args.mesh]),
                        Scalars=["POINTS", "Pressure"], LowerThreshold=1e30,
                        UpperThreshold=2e30)
        array = ("POINTS", "Pressure")
    elif args.case == "mixed":
        src = Clip(Input=XMLUnstructuredGridReader(FileName=[args.mesh]), ClipType="Plane")
        array = ("POINTS", "Pressure")
    elif args.case == "noarray":
        src = XMLUnstructuredGridReader(FileName=[args.mesh])
        array = ("POINTS", "NoSuchArray")
    elif args.case == "cellscalars":
        src = PointDatatoCellData(Input=Tetrahedralize(Input=Wavelet(WholeExtent=[0, 8, 0, 8, 0, 8])))
        array = ("CELLS", "RTData")

    view = CreateView("RenderView")
    view.ViewSize = [96, 96]
    view.OrientationAxesVisibility = 0
    disp = Show(src, view)
    disp.SetRepresentationType("TetVolume")
    if args.case == "noarray":
        disp.ColorArrayName = list(array)
    else:
        ColorBy(disp, array)
    view.ResetCamera()
    for mapper in ("TetVolume ray cast", "TetVolume cell projection"):
        disp.TetVolumeMapper = mapper
        for _ in range(3):  # a message once, not once per frame
            Render(view)
        SaveScreenshot(os.path.join(args.out, mapper.split()[-1] + ".png"), view,
                       ImageResolution=[96, 96])
    print("bad_input: done")


if __name__ == "__main__":
    # No sys.exit(): in pvbatch it finalizes Python before ParaView has
    # closed its windows (GLXBadContext at exit).
    main()
