"""The benchmark's render window: opened offscreen without multisampling on a
black background, and its frames saved as PNG through :mod:`tetvolume.images`."""


def import_rendering():
    """The tetvolume module, with VTK's OpenGL back ends registered (which must
    happen before anything renders)."""
    import tetvolume
    return tetvolume


def open_window(size):
    """An offscreen size x size vtkRenderWindow with one black renderer; (window, renderer)."""
    from vtkmodules.vtkRenderingCore import vtkRenderWindow
    win = vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetMultiSamples(0)
    win.SetSize(size, size)
    return win, new_renderer(win)


def new_renderer(win):
    """Replace the window's renderers by one new black one."""
    from vtkmodules.vtkRenderingCore import vtkRenderer
    win.GetRenderers().RemoveAllItems()
    ren = vtkRenderer()
    ren.SetBackground(0, 0, 0)
    win.AddRenderer(ren)
    return ren


def read_rgb(win):
    """The window's frame as (h, w, 3) uint8, top row first.

    vtkWindowToImageFilter renders the scene once more before it reads the
    back buffer, so this is a frame drawn after the timed ones at the same
    camera: VTK PT's first frame in a new GL context differs from its next
    ones (up to 15/255 on post.vtk), and the benchmark has always compared
    this settled frame.
    """
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
    grab = vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    return image_data_rgb(grab.GetOutput())


def image_data_rgb(image):
    """A vtkImageData of 8-bit RGB as (h, w, 3) uint8, top row first."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    w, h, _ = image.GetDimensions()
    arr = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)
    return np.ascontiguousarray(arr[::-1, :, :3])


def save_frame(win, path):
    """Write the window's last frame to a PNG."""
    from ..images import write_image
    write_image(path, read_rgb(win))
