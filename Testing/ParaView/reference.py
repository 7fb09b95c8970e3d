"""The exact reference (vtkTetVolumeReference, our VTK 9.1 build) of a
scene that pv_render.py rendered: the same mesh file, transfer function and
camera (ParaView's clipping range included), composited over black.

python reference.py --mesh mesh.vtu --camera DIR/raycast-oblique.json --out ref.png
"""
import argparse
import json

import tetvolume
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
from vtkmodules.vtkRenderingCore import vtkCamera, vtkColorTransferFunction, vtkVolumeProperty


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--mesh", required=True)
    ap.add_argument("--camera", required=True)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    with open(args.camera) as f:
        scene = json.load(f)

    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(args.mesh)
    reader.Update()
    tf = scene["transfer_function"]
    color = vtkColorTransferFunction()
    for x, r, g, b in tf["color"]:
        color.AddRGBPoint(x, r, g, b)
    opacity = vtkPiecewiseFunction()
    for x, a in tf["opacity"]:
        opacity.AddPoint(x, a)
    prop = vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(tf["unit_distance"])
    prop.ShadeOff()
    prop.SetInterpolationTypeToLinear()

    cam = vtkCamera()
    cam.SetPosition(scene["position"])
    cam.SetFocalPoint(scene["focal_point"])
    cam.SetViewUp(scene["view_up"])
    cam.SetViewAngle(scene["view_angle"])
    cam.SetParallelProjection(scene["parallel"])
    cam.SetParallelScale(scene["parallel_scale"])
    cam.SetClippingRange(scene["clipping_range"])

    ref = tetvolume.vtkTetVolumeReference()
    ref.SetInputData(reader.GetOutput())
    ref.SetScalarArrayName(scene["scalars"])
    ref.SetScalarMode(3 if scene["association"] == "POINTS" else 4)  # USE_POINT/CELL_FIELD_DATA
    ref.SetProperty(prop)
    ref.SetCamera(cam)
    ref.SetSize(scene["size"], scene["size"])
    ref.SetOpacityConvention(0)
    ref.SetBlendMode(1 if scene.get("blend") == "Maximum Intensity" else 0)
    if not ref.Render():
        raise SystemExit("reference.py: vtkTetVolumeReference.Render() failed")
    rgb = vtkImageData()
    tetvolume.vtkTetVolumeReference.CompositeOverBackground(ref.GetOutput(), [0.0, 0.0, 0.0], rgb)
    writer = vtkPNGWriter()
    writer.SetInputData(rgb)
    writer.SetFileName(args.out)
    writer.Write()


if __name__ == "__main__":
    main()
