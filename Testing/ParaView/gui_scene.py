# Run by `paraview --script` (gui_screenshot.sh): LOX post in the TetVolume
# representation with the "Viridis (matplotlib)" preset.
import os
from paraview.simple import *

mesh = os.environ["TETVOLUME_GUI_MESH"]
reader = XMLUnstructuredGridReader(registrationName="lox.vtu", FileName=[mesh])
view = GetActiveViewOrCreate("RenderView")
view.OrientationAxesVisibility = 0
view.UseFXAA = 0
disp = Show(reader, view)
disp.SetRepresentationType("TetVolume")
ColorBy(disp, ("POINTS", "VelocityMagnitude"))
disp.TetVolumeMapper = "TetVolume ray cast"
disp.ScalarOpacityUnitDistance = 3.0
pwf = GetOpacityTransferFunction("VelocityMagnitude")
lo, hi = reader.PointData["VelocityMagnitude"].GetRange()
pwf.Points = [lo, 0.0, 0.5, 0.0, lo + 0.2 * (hi - lo), 0.3, 0.5, 0.0,
              lo + 0.6 * (hi - lo), 0.05, 0.5, 0.0, hi, 0.8, 0.5, 0.0]
# ParaView's matplotlib preset: 256 nodes in Diverging space, which the
# mappers resample to fit their 4096 nodes.
lut = GetColorTransferFunction("VelocityMagnitude")
lut.ApplyPreset("Viridis (matplotlib)", True)
view.CameraPosition = [40.0, 22.0, 32.0]
view.CameraFocalPoint = [0.0, 0.0, 2.4]
view.CameraViewUp = [0.0, 0.0, 1.0]
SetActiveSource(reader)
view.ResetCamera()
Render(view)
if os.environ.get("TETVOLUME_GUI_VIEW_PNG"):
    SaveScreenshot(os.environ["TETVOLUME_GUI_VIEW_PNG"], view, ImageResolution=[400, 300])
if os.environ.get("TETVOLUME_GUI_DONE"):
    open(os.environ["TETVOLUME_GUI_DONE"], "w").close()
