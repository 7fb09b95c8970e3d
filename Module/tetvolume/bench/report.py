"""What the rows say: accuracy against the reference images, speed ratios, a
summary, and the Markdown report (``BENCHMARKS.md``).

PSNR, max and RMS error are :func:`tetvolume.images.compare`'s (RGB, the
errors here in 8-bit steps); identical images have an infinite PSNR, which
the JSON holds as ``Infinity`` (Python's json reads it back) and the tables
print as ``inf``.
"""

import math
import os
from collections import OrderedDict

from .measure import summarize

BASELINE_MAPPER = "vtk-pt"
#: Sizes up to this run first; larger sizes are what a time budget cuts.
BUDGET_SMALL_SIZE = 512

#: What each figure is, written into results.json and the report.
METHOD = OrderedDict(
    first_frame="wall clock of the first Render() of a fresh mapper until "
                "WaitForCompletion() returned (glFinish): mesh preparation, sort, uploads "
                "and the frame, in a GL context where another mapper of the same class "
                "already drew this dataset once in a 64x64 window (so shader compilation "
                "is not included, see cold start)",
    cold_start="the very first frame of the mapper class in the child's new GL context: "
               "this dataset, oblique camera, 64x64 window, shader compilation (Mesa's "
               "on-disk shader cache may be warm), GL set-up and mesh preparation",
    frame="wall clock of Render() + WaitForCompletion() per orbit frame (camera azimuth "
          "steps of 360/frames degrees around the focal point): sort, uploads, drawing",
    mapper_frame="ours only: the mapper's GetLastFrameMilliseconds() (CPU side of its "
                 "Render, not waiting for the GPU)",
    speedup_vs_vtk_pt="median frame time of vtk-pt divided by this mapper's, same scene "
                      "and run; >1 is faster than vtkProjectedTetrahedraMapper",
    sort_ms="InitTraversal() + draining GetNextCells(), outside the timed frames, at "
            "orbit camera positions; median",
    order_violations="interior faces ordered against their face plane, first camera",
    accuracy="PSNR / max / RMS error (RGB, 0..255; tetvolume.images.compare, inf for "
             "identical images) against vtkTetVolumeReference (exact, double precision, "
             "composited over black) of the first camera, at min(size, reference_size)",
    bytes="GPU bytes per tet and bytes uploaded per frame: ours only "
          "(GetGPUBytesPerTet, GetLastBytesUploaded); null = n/a (VTK's mappers are not "
          "instrumented)",
    transfer_function="TetVolumeTestUtilities.cxx MakeProperty: colour map of 5 nodes, 3 "
                      "opacity peaks whose interior nodes are not colour nodes, unit "
                      "distance = diagonal / 10; opacity convention 0 (a / unit)")


# ---------------------------------------------------------------------------
# Analysis

def accuracy(image, reference):
    """PSNR (dB), max and RMS error (8-bit steps) of two image files, and the size."""
    from ..images import compare
    c = compare(image, reference)
    return dict(psnr=c.psnr, max_error=round(c.max_error_8bit, 4), rmse=c.rmse * 255.0,
                compared_at=c.width)


def add_accuracy(rows, references, out):
    refs = {(r["dataset"], r["camera"], r["size"]): r for r in references}
    for row in rows:
        if "accuracy_image" not in row:
            continue
        size = None
        try:
            size = _png_width(os.path.join(out, row["accuracy_image"]))
            ref = refs.get((row["dataset"], row["camera"], size))
            if ref is None or ref.get("status") != "ok":
                row["accuracy"] = dict(error="no reference image at %d" % size)
                continue
            acc = accuracy(os.path.join(out, row["accuracy_image"]),
                           os.path.join(out, ref["image"]))
            acc.update(reference_image=ref["image"], image=row["accuracy_image"])
            row["accuracy"] = acc
        except Exception as exc:  # noqa: BLE001
            row["accuracy"] = dict(error="%s: %s" % (type(exc).__name__, exc), compared_at=size)


def _png_width(path):
    from ..images import as_imagebuf
    return as_imagebuf(path).spec().width


def median_frame_ms(row):
    return (row.get("frame_stats") or {}).get("median")


def add_ratios(rows):
    base = {r["scene"]: median_frame_ms(r) for r in rows
            if r["mapper"] == BASELINE_MAPPER and r["status"] == "ok"}
    for row in rows:
        b, t = base.get(row["scene"]), median_frame_ms(row)
        row["speedup_vs_vtk_pt"] = (b / t) if (b and t and row["status"] == "ok") else None


def summary(rows, cfg):
    s = OrderedDict()
    s["rows"] = len(rows)
    s["status_counts"] = OrderedDict()
    for r in rows:
        s["status_counts"][r["status"]] = s["status_counts"].get(r["status"], 0) + 1
    s["failures"] = [dict(mapper=r["mapper"], scene=r["scene"], status=r["status"],
                          reason=r.get("reason", "")) for r in rows
                     if r["status"] not in ("ok", "skipped", "unavailable")]
    per = OrderedDict()
    for m in cfg["mappers"]:
        mine = [r for r in rows if r["mapper"] == m and r["status"] == "ok"]
        ps = [r["accuracy"]["psnr"] for r in mine if "psnr" in r.get("accuracy", {})]
        sp = [r["speedup_vs_vtk_pt"] for r in mine if r.get("speedup_vs_vtk_pt")]
        bpt = [r["gpu_bytes_per_tet"] for r in mine if r.get("gpu_bytes_per_tet")]
        by_size = OrderedDict(
            (str(z), summarize([r["accuracy"]["psnr"] for r in mine if r["size"] == z
                                and "psnr" in r.get("accuracy", {})])) for z in cfg["sizes"])
        per[m] = dict(ok_rows=len(mine), psnr=summarize(ps), psnr_by_size=by_size,
                      speedup_vs_vtk_pt=summarize(sp), gpu_bytes_per_tet=summarize(bpt))
    s["per_mapper"] = per
    # Headline: LOX post at 512x512 (or the first dataset and size of the run).
    ds = "lox" if "lox" in cfg["datasets"] else cfg["datasets"][0]
    size = 512 if 512 in cfg["sizes"] else cfg["sizes"][0]
    head = [dict(mapper=r["mapper"], camera=r["camera"], status=r["status"],
                 frame_ms_median=median_frame_ms(r),
                 speedup_vs_vtk_pt=r.get("speedup_vs_vtk_pt"),
                 psnr=(r.get("accuracy") or {}).get("psnr"))
            for r in rows if r["dataset"] == ds and r["size"] == size]
    s["headline"] = dict(dataset=ds, size=size, rows=head)
    return s


# ---------------------------------------------------------------------------
# Markdown

def fmt(v, spec="%.1f", none="n/a"):
    if v is None:
        return none
    if isinstance(v, float) and math.isinf(v):
        return "inf" if v > 0 else "-inf"
    try:
        return spec % v
    except TypeError:
        return str(v)


def _frame_cell(row):
    st = row.get("frame_stats") or {}
    if st.get("median") is None:
        return "-"
    return "%s [%s-%s]" % (fmt(st["median"]), fmt(st["min"]), fmt(st["max"]))


def _sort_cells(row):
    s = row.get("sort")
    if not s:
        return "-", "-"
    if "error" in s and "sort_ms" not in s:
        return "error", "error"
    ms = (s.get("sort_ms") or {}).get("median")
    v = s.get("order_violations")
    vtxt = "-" if v is None else ("%d" % v + (" / %d" % s["interior_faces"]
                                             if s.get("interior_faces") else ""))
    return fmt(ms, "%.3g"), vtxt


def table_rows(results, dataset):
    """Markdown rows of one dataset's table."""
    lines = []
    for r in results["rows"]:
        if r["dataset"] != dataset:
            continue
        acc = r.get("accuracy") or {}
        sort_ms, viol = _sort_cells(r)
        up = (r.get("bytes_uploaded_per_frame") or {}).get("median")
        status = r["status"]
        if status not in ("ok", "skipped", "unavailable"):
            status = "**%s**" % status
        psnr = fmt(acc.get("psnr")) if "psnr" in acc else "-"
        if "psnr" in acc and acc.get("compared_at") != r["size"]:
            psnr += " @%d" % acc["compared_at"]
        ok = r["status"] == "ok"
        lines.append("| %d | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["size"], r["camera"], r["mapper"], status,
            fmt(r.get("first_frame_ms"), "%.0f", "-"), _frame_cell(r),
            fmt(r.get("speedup_vs_vtk_pt"), "%.2f", "-"), psnr,
            fmt(acc.get("max_error"), "%.0f", "-"),
            fmt(r.get("gpu_bytes_per_tet"), "%.1f") if ok else "-",
            fmt(up, "%.0f") if ok else "-", sort_ms + " | " + viol))
    return lines


TABLE_HEADER = ("| size | camera | mapper | status | first frame ms | frame ms median [min-max] "
                "| x VTK PT speed | PSNR dB | max err | GPU B/tet | upload B/frame | sort ms "
                "| order violations / interior faces |\n"
                "|---:|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")


def _setup_lines(results):
    m, gl, st = results["machine"], results.get("gl", {}), results["settings"]
    L = ["- Machine: %s, %s cores, %s GiB, %s (load average at start %s)" % (
        m.get("cpu_model"), m.get("cores"), m.get("memory_gib", "?"), m.get("platform"),
        ", ".join("%.2f" % x for x in m.get("load_average_at_start", []))),
        "- OpenGL: vendor `%s`, renderer `%s`, version `%s`" % (
            gl.get("vendor", "?"), gl.get("renderer", "?"), gl.get("version", "?")),
        "- VTK %s, Python %s, numpy %s" % (m.get("vtk"), m.get("python"), m.get("numpy")),
        "- Sizes %s, cameras %s, %d orbit frames after the first, reference at up to "
        "%d px, %.0f s timeout per scene%s" % (
            ", ".join("%dx%d" % (s, s) for s in st["sizes"]), ", ".join(st["cameras"]),
            st["frames"], st["reference_size"], st["timeout"],
            ", quick mode" if st.get("quick") else "")]
    if st.get("budget_minutes"):
        L.append("- Time budget %g minutes: sizes up to %d px run first (GPU-side mappers, "
                 "then the CPU ones), larger sizes after, smallest mesh first"
                 % (st["budget_minutes"], BUDGET_SMALL_SIZE))
    if st.get("jobs", 1) > 1:
        L.append("- **%d child processes ran at a time: the timings disturb each other** "
                 "(this run checks completeness, it is no measurement)" % st["jobs"])
    return L


def _method_lines(results):
    st = results["settings"]
    L = ["- **%s**: %s." % (k.replace("_", " "), v) for k, v in results["method"].items()]
    L.append("- **PSNR `@N`**: compared on an extra NxN render of the same camera by the "
             "same mapper, since the reference was rendered at NxN.")
    skips = [r for r in results["rows"] if r["status"] == "skipped"]
    budget_cut = [r for r in skips if r["reason"].startswith("skipped (time budget)")]
    skipped = sorted({r["reason"] for r in skips} - {r["reason"] for r in budget_cut})
    L.append("- Skipped scenes (SKIP_RULES in tetvolume/bench/scenes.py; `--no-skip` runs "
             "them): %s." % ("; ".join(skipped) if skipped else "none"))
    cut = OrderedDict()
    for r in budget_cut:
        key = "%s on %s at %d px" % (r["mapper"], r["dataset"], r["size"])
        cut[key] = cut.get(key, 0) + 1
    if cut:
        L.append("- **Cut by the %g-minute time budget** (`--budget-minutes`; each would have "
                 "taken longer than the time left, judged from the same mapper and dataset at "
                 "a smaller size; the rows give the estimates): %s." % (
                     st.get("budget_minutes"), "; ".join(cut)))
    return L


def _dataset_lines(results, ds, info):
    L = ["## %s" % info["title"], "",
         "%s points, %s tets, scalars %s, range %s." % (
             info.get("points", "?"), info.get("tets", "?"), info.get("scalar_name", "?"),
             ", ".join("%.4g" % x for x in info.get("scalar_range", [])))]
    refs = [r for r in results["references"] if r["dataset"] == ds]
    L.append("Reference render time: %s." % ", ".join(
        "%s %d px %s" % (r["camera"], r["size"], ("%.1f s" % r["seconds"])
                         if r.get("status") == "ok" else r.get("status")) for r in refs))
    colds = []
    for mk in results["mappers"]:
        r = next((x for x in results["rows"] if x["dataset"] == ds and x["mapper"] == mk
                  and x.get("cold_start_ms") is not None), None)
        if r is not None:
            colds.append("%s %.0f ms" % (mk, r["cold_start_ms"]))
    if colds:
        L.append("Cold start (first frame of the mapper class in a new GL context, 64x64): "
                 "%s." % ", ".join(colds))
    return L + ["", TABLE_HEADER] + table_rows(results, ds) + [""]


def markdown_report(results):
    L = ["# TetVolume benchmark", "",
         "Generated %s by `%s` in %.0f s." % (results["generated"], " ".join(results["command"]),
                                             results.get("wall_seconds", 0)), ""]
    L += _setup_lines(results)
    L += ["", "## What the figures include", ""] + _method_lines(results)
    L += ["", "## Headline", ""] + headline_lines(results)
    L += ["", "## Mappers", ""]
    for k, v in results["mappers"].items():
        L.append("- `%s`: %s%s" % (k, v["classes"], "" if v["available"] else
                                   " (not in this build)"))
    L.append("")
    for ds, info in results["datasets"].items():
        L += _dataset_lines(results, ds, info)
    L += ["## Failures", ""]
    fails = results["summary"]["failures"]
    if not fails:
        L.append("None.")
    for f in fails:
        L.append("- `%s` on %s: %s (%s)" % (f["mapper"], f["scene"], f["status"], f["reason"]))
    L.append("")
    plots = results.get("plots") or {}
    if plots and "error" not in plots:
        L += ["## Plots", ""] + ["- %s: `%s`" % (k, p) for k, p in plots.items()] + [""]
    return "\n".join(L) + "\n"


def headline_lines(results):
    s = results["summary"]
    h = s["headline"]
    title = results["datasets"].get(h["dataset"], {}).get("title", h["dataset"])
    L = ["%s at %dx%d, median frame time (ms) and speed relative to "
         "vtkProjectedTetrahedraMapper with its default sort (x VTK PT, >1 = faster):"
         % (title, h["size"], h["size"]), ""]
    cams = list(results["cameras"])
    L.append("| mapper | " + " | ".join(cams) + " |")
    L.append("|---|" + "---:|" * len(cams))
    for m in results["mappers"]:
        cells = []
        for c in cams:
            r = next((x for x in h["rows"] if x["mapper"] == m and x["camera"] == c), None)
            if r is None:
                cells.append("-")
            elif r["status"] != "ok":
                cells.append(r["status"])
            else:
                cells.append("%s ms (x%s)" % (fmt(r["frame_ms_median"]),
                                             fmt(r["speedup_vs_vtk_pt"], "%.2f", "-")))
        L.append("| %s | %s |" % (m, " | ".join(cells)))
    L.append("")
    sizes = [str(z) for z in results["settings"]["sizes"]]
    L.append("PSNR against the exact reference over the successful scenes of each size "
             "(median [min-max] dB, n scenes), GPU bytes per tet (median [min-max] over all "
             "datasets):")
    L.append("")
    L.append("| mapper | ok rows | " + " | ".join("PSNR %s px" % z for z in sizes)
             + " | GPU B/tet |")
    L.append("|---|---:|" + "---:|" * len(sizes) + "---:|")

    def cell(ps):
        if not ps or not ps["n"]:
            return "-"
        return "%s [%s-%s], n=%d" % (fmt(ps["median"]), fmt(ps["min"]), fmt(ps["max"]),
                                     ps["n"])
    for m, p in s["per_mapper"].items():
        b = p["gpu_bytes_per_tet"]
        by = p.get("psnr_by_size") or {}
        L.append("| %s | %d | %s | %s |" % (
            m, p["ok_rows"], " | ".join(cell(by.get(z)) for z in sizes),
            "%s [%s-%s]" % (fmt(b["median"]), fmt(b["min"]), fmt(b["max"]))
            if b["n"] else "n/a"))
    return L
