"""Bad input for the TetVolume representation in pvbatch (any rank count).

pvbatch bad_input.py --plugin TetVolume.so --case NAME --mesh mesh.vtu --out DIR
python bad_input.py --list     the cases as JSON: NAME -> {message, ranks, lit}
    message  what the log must say ("" : no error at all)
    ranks    "all": every rank says it ("on rank r of n"), "some": one at least
    lit      the picture must show the volume (rendered despite the problem)
    match_one_rank  the pictures must be those of the same case on 1 rank
Prints "bad_input: lit N" per mapper (pixels not background) and
"bad_input: done" when the case rendered to the end.
"""
import argparse
import json
import os
import sys

# Messages of vtkTetVolumeRepresentation::CheckPiece and of the mappers.
CASES = {
    # Triangles only: nothing 3D to render, said by every rank.
    "surface": dict(message="it has no 3D cells (only points, lines or surfaces)",
                    ranks="all", lit=False),
    # Tets everywhere, plus triangles on rank 1 only (its piece's surface):
    # the tets are drawn, the rank(s) holding the triangles say so.
    "surfaceonerank": dict(message="are not 3D (points, lines or surfaces) and are not drawn",
                           ranks="some", lit=True),
    # No cells at all (a threshold that keeps none): every piece empty.
    "empty": dict(message="", ranks=None, lit=False),
    # A handful of tets (1 and 5, all on rank 0 before the redistribution):
    # ParaView's kd-tree gets a few points; rendered, no message.
    "tiny1": dict(message="", ranks=None, lit=True),
    "tiny5": dict(message="", ranks=None, lit=True),
    # Tets and wedges (post.vtu clipped by a plane): split into tets.
    "mixed": dict(message="", ranks=None, lit=True),
    # An array that is in no piece.
    "noarray": dict(message="it has no point array 'NoSuchArray'", ranks="all", lit=False),
    # The array removed on rank 1 only (before the redistribution, which
    # then drops it wherever pieces with and without it are joined).
    "piecenoarray": dict(message="it has no point array 'RTData'", ranks="some", lit=False),
    # Cell scalars.
    "cellscalars": dict(message="", ranks=None, lit=True),
    # A Wavelet's pieces (one per rank, tetrahedralized) with Merge
    # Duplicate Points, which joins the pieces' seam (their shared points are
    # copies): the picture is the one-rank picture (run_case compares them).
    "piecesmerged": dict(message="", ranks=None, lit=True, match_one_rank=True),
    # The same with ghost cells (GhostCellsGenerator: a layer of the
    # neighbour's cells, vtkGhostType DUPLICATECELL): not drawn twice.
    "ghosts": dict(message="", ranks=None, lit=True, match_one_rank=True),
    # The pieces without Merge Duplicate Points: the ray caster differs from
    # one rank at a few pixels along the seam (README, "In ParaView"); not
    # in the ctest entries.
    "pieces": dict(message="", ranks=None, lit=True, match_one_rank=True),
}

RANK1 = """
from vtkmodules.vtkParallelCore import vtkMultiProcessController
out = self.GetOutput()
out.ShallowCopy(self.GetInput())
if vtkMultiProcessController.GetGlobalController().GetLocalProcessId() == 1:
%s
"""
DROP_ARRAY = "    out.GetPointData().RemoveArray('RTData')"
ADD_SURFACE = """    from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
    from vtkmodules.vtkFiltersCore import vtkAppendFilter
    surface = vtkDataSetSurfaceFilter()
    surface.SetInputData(self.GetInput())
    append = vtkAppendFilter()
    append.AddInputData(self.GetInput())
    append.AddInputConnection(surface.GetOutputPort())
    append.Update()
    out.ShallowCopy(append.GetOutput())"""


def lit_pixels(png):
    from paraview.vtk.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader
    reader = vtkPNGReader()
    reader.SetFileName(png)
    reader.Update()
    pixels = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())[:, :3].astype(int)
    background = pixels[0]
    return int((abs(pixels - background).sum(axis=1) > 0).sum())


def tiny_mesh(mesh, count, out):
    """Cells 4000.. of the mesh (the script runs on rank 0 only)."""
    from vtkmodules.vtkCommonCore import vtkIdList
    from vtkmodules.vtkFiltersCore import vtkExtractCells  # VTK 9.2 (ParaView 5.11)
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader, vtkXMLUnstructuredGridWriter
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(mesh)
    ids = vtkIdList()
    for i in range(count):
        ids.InsertNextId(4000 + i)
    extract = vtkExtractCells()
    extract.SetInputConnection(reader.GetOutputPort())
    extract.SetCellList(ids)
    path = os.path.join(out, "tiny%d.vtu" % count)
    writer = vtkXMLUnstructuredGridWriter()
    writer.SetInputConnection(extract.GetOutputPort())
    writer.SetFileName(path)
    writer.Write()
    return path


def main():
    if "--list" in sys.argv:
        print(json.dumps(CASES))
        return
    from paraview.simple import (Clip, ColorBy, CreateView, GhostCellsGenerator, LoadPlugin,
                                 MergeBlocks, PointDatatoCellData, ProgrammableFilter, Render,
                                 SaveScreenshot, Show, Sphere, Tetrahedralize, Threshold,
                                 Wavelet, XMLUnstructuredGridReader)
    ap = argparse.ArgumentParser()
    ap.add_argument("--plugin", required=True)
    ap.add_argument("--case", required=True, choices=sorted(CASES))
    ap.add_argument("--mesh", required=True)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    LoadPlugin(args.plugin, remote=False, ns=globals())

    array = ("POINTS", "RTData")
    wavelet = Tetrahedralize(Input=Wavelet(WholeExtent=[0, 8, 0, 8, 0, 8]))
    if args.case == "surface":
        src = MergeBlocks(Input=Sphere())
        array = ("POINTS", "Normals")
    elif args.case == "surfaceonerank":
        src = ProgrammableFilter(Input=wavelet, Script=RANK1 % ADD_SURFACE)
    elif args.case == "empty":
        src = Threshold(Input=XMLUnstructuredGridReader(FileName=[args.mesh]),
                        Scalars=["POINTS", "Pressure"], LowerThreshold=1e30,
                        UpperThreshold=2e30)
        array = ("POINTS", "Pressure")
    elif args.case in ("tiny1", "tiny5"):
        src = XMLUnstructuredGridReader(FileName=[tiny_mesh(args.mesh, int(args.case[4:]),
                                                            args.out)])
        array = ("POINTS", "Pressure")
    elif args.case == "mixed":
        src = Clip(Input=XMLUnstructuredGridReader(FileName=[args.mesh]), ClipType="Plane")
        array = ("POINTS", "Pressure")
    elif args.case == "noarray":
        src = XMLUnstructuredGridReader(FileName=[args.mesh])
        array = ("POINTS", "NoSuchArray")
    elif args.case == "piecenoarray":
        src = ProgrammableFilter(Input=wavelet, Script=RANK1 % DROP_ARRAY)
    elif args.case == "ghosts":
        src = GhostCellsGenerator(Input=wavelet, BuildIfRequired=0)
    elif args.case in ("pieces", "piecesmerged"):
        src = wavelet
    elif args.case == "cellscalars":
        src = PointDatatoCellData(Input=wavelet)
        array = ("CELLS", "RTData")

    view = CreateView("RenderView")
    view.ViewSize = [96, 96]
    view.OrientationAxesVisibility = 0
    view.UseFXAA = 0
    disp = Show(src, view)
    disp.SetRepresentationType("TetVolume")
    if args.case == "noarray":
        disp.ColorArrayName = list(array)
    else:
        ColorBy(disp, array)
    if CASES[args.case].get("match_one_rank"):
        # Each rank stops its part of a ray at the threshold (README).
        disp.TetVolumeOpacityThreshold = 1.0
        # ParaView's default comes from the cell count, ghost cells included
        # (a 2-rank picture with ghosts would be another transfer function).
        disp.ScalarOpacityUnitDistance = 1.0
        disp.TetVolumeMergeDuplicatePoints = int(args.case != "pieces")
    view.ResetCamera()
    print("bad_input: %d cells" % src.GetDataInformation().GetNumberOfCells())
    for mapper in ("TetVolume ray cast", "TetVolume cell projection"):
        disp.TetVolumeMapper = mapper
        for _ in range(3):  # a message once, not once per frame
            Render(view)
        png = os.path.join(args.out, mapper.split()[-1] + ".png")
        SaveScreenshot(png, view, ImageResolution=[96, 96])
        print("bad_input: lit %d (%s)" % (lit_pixels(png), mapper))
    print("bad_input: done")


if __name__ == "__main__":
    # No sys.exit(): in pvbatch it finalizes Python before ParaView has
    # closed its windows (GLXBadContext at exit).
    main()
