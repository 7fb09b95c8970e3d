"""``tetvolume bench``: render a fixed set of scenes with every mapper and
measure speed, memory, visibility-sort quality and accuracy.

Usage::

    tetvolume bench --data Data --out out/bench            # the full run
    tetvolume bench --data Data --out out/bench --quick    # CI-sized
    tetvolume bench --interleaved --datasets lox --sizes 512
    python -m tetvolume.bench ...                          # the same

It opens windows: on a machine without a display run it under
``xvfb-run -a``; when no window can be opened it says so once and exits
with status 1.

The modules, one job each:

- :mod:`.scenes`: the datasets, their transfer function, the cameras, the
  scenes left out (SKIP_RULES); the mappers are :mod:`tetvolume.mappers`'.
- :mod:`.command`: the options and what each kind of run starts.
- :mod:`.schedule`: the full run: tasks in order, the time budget, the rows.
- :mod:`.runner`: child processes, their timeouts and crashes, the display probe.
- :mod:`.worker`: the child: one dataset's scenes with one mapper or the reference.
- :mod:`.window`: the render window, frames saved as PNG.
- :mod:`.measure`: summaries of timings, the machine and GL strings.
- :mod:`.report`: accuracy, speed ratios, summary and ``BENCHMARKS.md``.
- :mod:`.plots`: frame-time and PSNR plots, the contact sheet.
- :mod:`.interleave`: ``--interleaved``, the mappers frame by frame in turn.
- :mod:`.interactive`: ``python -m tetvolume.bench.interactive``, interactive frames
  (a raised desired update rate, AutoAdjustSampleDistances) against the still one.

What it measures
----------------
Scenes: each dataset of :data:`.scenes.DATASETS` at each size (square
windows) with each camera of :data:`.scenes.CAMERAS` (an oblique perspective
view, a parallel view and a perspective close-up whose near plane cuts the
mesh), one fixed transfer function per dataset.

Mappers (:data:`tetvolume.mappers.MAPPERS`, named as ``tetvolume render``
names them; the old names ``cellproj``, ``zsweep`` and ``bunyk`` are still
taken by ``--mappers``): ours (``raycast``, and ``projection`` with its MPVONC
sort), vtkProjectedTetrahedraMapper with its default vtkCellCenterDepthSort
(``vtk-pt``) and with our vtkMPVONCVisibilitySort (``vtk-pt-mpvonc``),
vtkUnstructuredGridVolumeZSweepMapper (``vtk-zsweep``) and
vtkUnstructuredGridVolumeRayCastMapper (``vtk-bunyk``), both with
vtkUnstructuredGridPartialPreIntegration.

Every (mapper, dataset, size) runs in a child process, so a mapper that
segfaults, aborts or hangs on a scene becomes a row saying so
(``crashed (SIGSEGV)``, ``timeout``) and the remaining scenes go on in a
fresh child (:mod:`.runner`).

Run time: SKIP_RULES leaves out what is known to take far too long (ZSweep
on the two large meshes, both CPU mappers above 512x512), and the full run
has a time budget (``--budget-minutes``, 25 by default; :mod:`.schedule`).

Per mapper and scene:

* ``first_frame_ms``: wall clock of the first ``Render()`` of a fresh mapper
  until the GL work finished (``vtkRenderWindow.WaitForCompletion()``, i.e.
  glFinish): mesh preparation, sort, uploads and the frame.  Each child first
  draws the dataset once with another mapper of the same class in a 64x64
  window (``cold_start_ms``: shader compilation, Mesa's on-disk shader cache
  may make that warm, GL set-up and a mesh preparation), so that every
  scene's first frame is measured in the same state.
* ``frame_ms``: each frame of an orbit after it (the camera goes around the
  focal point in ``--frames`` equal azimuth steps), wall clock of
  ``Render()`` + ``WaitForCompletion()``: sort, uploads, drawing and the
  window's own work, everything a user waits for.  Median, min, max and
  quartiles.  Our mappers' own ``GetLastFrameMilliseconds()`` (CPU-side,
  without waiting for the GPU) is reported beside it.  Our mappers render the
  timed frames with ``CollectStatistics`` off (it reads back one float per
  pixel); one extra untimed frame with it on gives the tets visited.
* ``speedup_vs_vtk_pt``: median frame time of vtkProjectedTetrahedraMapper
  (default sort) divided by this mapper's, same scene, same run (>1: faster).
* GPU bytes per tet and bytes uploaded per frame: ours report them
  (``GetGPUBytesPerTet``, ``GetLastBytesUploaded``); VTK's mappers are not
  instrumented, so these are ``null`` (n/a), not estimates.
* Sorts: ``sort_ms`` is the wall clock of the mapper's visibility sort's
  ``InitTraversal()`` plus draining all ``GetNextCells()`` batches, measured
  outside the timed frames at the orbit's camera positions (median), the
  same way for vtkCellCenterDepthSort and MPVONC; MPVONC's own
  ``GetLastSortTime()`` during the frames is ``sort_internal_ms``.
  ``order_violations``: interior faces whose two tets the sort orders against
  the face plane, at the first camera (MPVONC: ``CountOrderViolations()``;
  cell-centre sort: graded by a vtkMPVONCVisibilitySort,
  ``CountOrderViolations(cellCenterSort)``).
* Accuracy: :func:`tetvolume.images.compare`'s PSNR (dB over RGB; infinite
  for identical images: ``Infinity`` in the JSON, ``inf`` in the tables),
  max and RMS error (in 8-bit steps) against the exact CPU reference
  (vtkTetVolumeReference, double precision) of the first camera, both
  composited over black.  The reference is rendered at
  ``min(size, --reference-size)``; when that is smaller than the scene, the
  mapper renders the same camera once more at the reference size for the
  comparison (``accuracy.compared_at``).  ZSweep and Bunyk are measured like
  every other mapper, never used as reference.

Output in ``--out``: ``results.json`` (everything, with machine and GL
strings), ``BENCHMARKS.md`` (tables), ``frame_times.png``, ``psnr.png``,
``contact_sheet.png`` (one row per scene, reference first, one column per
mapper) and ``images/`` (every image), ``work/`` (specs and child logs).
"""

from .command import main  # noqa: F401
