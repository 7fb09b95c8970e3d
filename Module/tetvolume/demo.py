"""``tetvolume demo``: the LOX post with each mapper, side by side.

The NASA Liquid-Oxygen Post (``DATA/lox-post/postxyz.bin`` + ``postq.bin``,
PLOT3D function 153, velocity magnitude; 109,744 points, 513,375 tets after
splitting) is rendered at 512x512 with one fixed transfer function
(:data:`tetvolume.transfer.DEMO_CMAP` and the multi-peak
:data:`tetvolume.transfer.DEMO_OPACITY_NODES`) and one fixed camera by

- ``vtkGPUTetraRayCastMapper`` -> ``OUT/lox-raycast.png``
- ``vtkGPUCellProjectionMapper`` -> ``OUT/lox-projection.png`` (when built)
- VTK's ``vtkProjectedTetrahedraMapper`` -> ``OUT/lox-vtk-pt.png``

and the three go side by side, labelled with the mapper and its times, into
``OUT/lox-side-by-side.png``.  For each mapper the time to the first frame
(mesh preparation, upload, shader compilation, the frame) and the time of a
following frame (same camera) are printed.
"""

import os
import time

from .errors import InputError

LOX_FILES = ("lox-post/postxyz.bin", "lox-post/postq.bin")
LOX_FUNCTION = 153

#: (method, output name, label) in the order of the side-by-side image.
DEMO_METHODS = (
    ("raycast", "lox-raycast.png", "vtkGPUTetraRayCastMapper"),
    ("projection", "lox-projection.png", "vtkGPUCellProjectionMapper"),
    ("vtk-pt", "lox-vtk-pt.png", "VTK vtkProjectedTetrahedraMapper"),
)

#: The demo's camera: turns after fitting the mesh (degrees) and zoom.
DEMO_VIEW = dict(azimuth=-30.0, elevation=-50.0, zoom=1.45, roll=0.0)


def _render_one(data, method, prop, name, size, progress):
    from ._vtkutil import captured_vtk_messages
    from .render import OffscreenScene

    scene = OffscreenScene(data, method, prop, "point", name, size=size, progress=progress)
    try:
        scene.set_view(**DEMO_VIEW)
        progress.say(f"{method}: first frame (mesh preparation, upload, shaders)...")
        with captured_vtk_messages() as messages:
            first = scene.render()
            image = scene.read_rgb()
            scene.renderer.GetActiveCamera().Azimuth(0.0)
            scene.renderer.GetActiveCamera().Modified()
            following = scene.render()
        error = scene.input_error() or messages.first_error()
        if error:
            raise InputError(f"{method}: the LOX post did not render: {error}")
        mapper_ms = None
        if hasattr(scene.mapper, "GetLastFrameMilliseconds"):
            mapper_ms = scene.mapper.GetLastFrameMilliseconds()
        return dict(image=image, first_ms=first, next_ms=following, mapper_ms=mapper_ms,
                    tets=scene.number_of_tets(), bytes_per_tet=scene.gpu_bytes_per_tet(),
                    mapper=scene.mapper.GetClassName())
    finally:
        scene.close()


def side_by_side(panels, path, title=None):
    """Write panels [(label, image)] next to each other with matplotlib (Agg)."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    n = len(panels)
    h, w = panels[0][1].shape[:2]
    dpi = 100
    fig, axes = plt.subplots(1, n, figsize=(n * w / dpi, h / dpi + 0.9), dpi=dpi,
                             facecolor="black", squeeze=False)
    for ax, (label, img) in zip(axes[0], panels):
        ax.set_facecolor("black")
        ax.set_xticks([])
        ax.set_yticks([])
        for spine in ax.spines.values():
            spine.set_visible(False)
        ax.imshow(img)
        ax.set_title(label, color="white", fontsize=10)
    if title:
        fig.suptitle(title, color="white", fontsize=11)
    fig.tight_layout()
    fig.savefig(path, facecolor="black")
    plt.close(fig)
    return path


def run_demo(data_dir, out_dir, size=(512, 512), progress=None):
    """Render the demo; returns {method: result dict}."""
    from . import readers, render, transfer
    from ._vtkutil import ProgressPrinter
    from .images import write_image

    progress = progress or ProgressPrinter()
    xyz, q = (os.path.join(data_dir, f) for f in LOX_FILES)
    for f in (xyz, q):
        if not os.path.exists(f):
            raise InputError(f"{f}: no such file (is --data the project's Data folder?)")
    os.makedirs(out_dir, exist_ok=True)

    t0 = time.perf_counter()
    data = readers.read_dataset(xyz, q, function=LOX_FUNCTION, progress=progress)
    assoc, name = readers.select_scalars(data, readers.PLOT3D_FUNCTIONS[LOX_FUNCTION])
    values = render.scalar_values(data, assoc, name)
    scalar_range = transfer.resolve_clim(None, values)
    prop = transfer.demo_property(scalar_range, transfer.default_opacity_unit_distance(data))
    print(f"LOX post: {data.GetNumberOfPoints():,} points, {data.GetNumberOfCells():,} cells, "
          f"{name} {scalar_range[0]:.4g} to {scalar_range[1]:.4g} "
          f"(read in {time.perf_counter() - t0:.2f} s); {size[0]}x{size[1]} images in {out_dir}")

    results, panels = {}, []
    for method, filename, label in DEMO_METHODS:
        r = _render_one(data, method, prop, name, size, progress)
        path = os.path.join(out_dir, filename)
        write_image(path, r["image"])
        results[method] = r
        extra = f", {r['bytes_per_tet']:.1f} GPU bytes/tet" if r["bytes_per_tet"] else ""
        print(f"{label}: time to first frame {r['first_ms']:.0f} ms, following frame "
              f"{r['next_ms']:.0f} ms, {r['tets']:,} tets{extra} -> {path}")
        panels.append((f"{label}\nfirst frame {r['first_ms']:.0f} ms, next {r['next_ms']:.0f} ms",
                       r["image"]))

    path = os.path.join(out_dir, "lox-side-by-side.png")
    side_by_side(panels, path, title=f"LOX post, {name} (PLOT3D function {LOX_FUNCTION})")
    print(f"side by side -> {path}")
    return results
