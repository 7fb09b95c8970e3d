"""The ParaView half of the test scenes (tvscene.py holds the VTK-free
half): the mesh read, a Render View set for exact pictures and the
TetVolume representation with the scenes' transfer function.  Shared by
pv_render.py (the tests) and scaling.py (docs/SCALING.md); import it after
paraview.simple is importable (pvbatch, pvpython)."""
import tvscene
from paraview import simple as pv


def load(mesh, scalars, association="POINTS"):
    """The reader, the mesh's bounds and the scenes' transfer function for
    the chosen array's range."""
    reader = pv.XMLUnstructuredGridReader(FileName=[mesh])
    reader.UpdatePipeline()
    bounds = reader.GetDataInformation().GetBounds()
    arrays = reader.PointData if association == "POINTS" else reader.CellData
    length = sum((bounds[2 * i + 1] - bounds[2 * i]) ** 2 for i in range(3)) ** 0.5
    return reader, bounds, tvscene.transfer_function(arrays[scalars].GetRange(), length)


def view(size):
    v = pv.CreateView("RenderView")
    v.ViewSize = [size, size]
    v.OrientationAxesVisibility = 0
    v.UseColorPaletteForBackground = 0
    v.Background = [0.0, 0.0, 0.0]
    v.EnableRenderOnInteraction = 0
    # Exact pictures: no FXAA (on by default in ParaView's settings; it
    # smooths edges of the composited image) and no lossy image compression
    # between server and client (LZ4 at quality 3 reduces the colours).
    v.UseFXAA = 0
    v.CompressorConfig = "NULL"
    return v


def show(reader, v, scalars, tf, mapper, association="POINTS"):
    """The TetVolume representation of reader in v, coloured by scalars
    with tf, mapper a key of tvscene.MAPPERS."""
    disp = pv.Show(reader, v)
    disp.SetRepresentationType("TetVolume")
    pv.ColorBy(disp, (association, scalars))
    lut = pv.GetColorTransferFunction(scalars)
    lut.AutomaticRescaleRangeMode = "Never"
    lut.ColorSpace = "RGB"
    lut.Discretize = 0
    lut.RGBPoints = [x for node in tf["color"] for x in node]
    pv.GetOpacityTransferFunction(scalars).Points = [
        x for s, a in tf["opacity"] for x in (s, a, 0.5, 0.0)]
    disp.ScalarOpacityUnitDistance = tf["unit_distance"]
    disp.TetVolumeMapper = tvscene.MAPPERS[mapper]
    return disp


def set_camera(v, cam):
    """cam: a tvscene.camera."""
    v.CameraPosition = cam["position"]
    v.CameraFocalPoint = cam["focal_point"]
    v.CameraViewUp = cam["view_up"]
    v.CameraViewAngle = cam["view_angle"]
    v.CameraParallelProjection = 1 if cam["parallel"] else 0
    v.CameraParallelScale = cam["parallel_scale"]
