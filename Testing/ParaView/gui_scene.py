# Run by `paraview --script` (gui_screenshot.sh): LOX post in the TetVolume
# representation, the property panel showing the mapper choice.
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
# A few colour nodes (the tests' map): with the "Viridis (matplotlib)"
# preset the mappers refuse the colour map (more than 4096 nodes reach
# them from the GUI; see the report).
lut = GetColorTransferFunction("VelocityMagnitude")
lut.ColorSpace = "RGB"
lut.RGBPoints = [lo, 0.05, 0.15, 0.6, lo + 0.25 * (hi - lo), 0.0, 0.7, 0.9,
                 lo + 0.5 * (hi - lo), 0.2, 0.85, 0.2, lo + 0.75 * (hi - lo), 1.0, 0.85, 0.1,
                 hi, 0.9, 0.1, 0.05]
view.CameraPosition = [40.0, 22.0, 32.0]
view.CameraFocalPoint = [0.0, 0.0, 2.4]
view.CameraViewUp = [0.0, 0.0, 1.0]
SetActiveSource(reader)
view.ResetCamera()
Render(view)
if os.environ.get("TETVOLUME_GUI_VIEW_PNG"):
    SaveScreenshot(os.environ["TETVOLUME_GUI_VIEW_PNG"], view, ImageResolution=[400, 300])
