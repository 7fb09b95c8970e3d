"""The benchmark's plots (matplotlib, Agg): frame times, PSNR, and a contact
sheet of every scene's first-camera image beside the exact reference."""

import math
import os
from collections import OrderedDict

#: Where the PSNR plot draws identical images (infinite PSNR), marked "inf".
PSNR_INF_BAR = 100.0


def _pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def write_plots(results, out):
    """frame_times.png, psnr.png and contact_sheet.png in out; {name: relative path}."""
    plt = _pyplot()
    mappers = [m for m, v in results["mappers"].items() if v["available"]]
    paths = OrderedDict()
    paths["frame_times"] = _grouped(
        plt, results, mappers, _frame_metric, "ms per frame (log)", out, "frame_times.png",
        "Median orbit frame time (bars: min-max; Render + WaitForCompletion; X = failed)", True)
    paths["psnr"] = _grouped(
        plt, results, mappers, _psnr_metric, "PSNR dB vs exact reference", out, "psnr.png",
        "PSNR against vtkTetVolumeReference (X = failed, inf = identical)", False)
    paths["contact_sheet"] = contact_sheet(results, out, mappers)
    return paths


def _frame_metric(r):
    st = r.get("frame_stats") or {}
    if st.get("median") is None:
        return None
    return st["median"], st["min"], st["max"]


def _psnr_metric(r):
    a = r.get("accuracy") or {}
    if "psnr" not in a:
        return None
    v = PSNR_INF_BAR if math.isinf(a["psnr"]) else a["psnr"]
    return v, v, v


def _grouped(plt, results, mappers, metric, ylabel, out, fname, title, log):
    """One bar chart per size: a group per (dataset, camera), a bar per mapper."""
    import numpy as np
    sizes = results["settings"]["sizes"]
    groups = [(d, c) for d in results["datasets"] for c in results["cameras"]]
    by = {(r["mapper"], r["dataset"], r["size"], r["camera"]): r for r in results["rows"]}
    colors = plt.get_cmap("tab10")
    fig, axes = plt.subplots(len(sizes), 1, figsize=(max(8, 1.1 * len(groups) + 2),
                                                     3.6 * len(sizes)), squeeze=False)
    width = 0.8 / max(1, len(mappers))
    for ax, size in zip(axes[:, 0], sizes):
        x = np.arange(len(groups))
        for i, m in enumerate(mappers):
            offset = (i - len(mappers) / 2 + 0.5) * width
            vals, lo, hi = [], [], []
            for g, (d, c) in enumerate(groups):
                r = by.get((m, d, size, c))
                v = metric(r) if r is not None and r["status"] == "ok" else None
                vals.append(v[0] if v else np.nan)
                lo.append(v[1] if v else np.nan)
                hi.append(v[2] if v else np.nan)
                if r is not None and r["status"] not in ("ok", "skipped", "unavailable"):
                    ax.text(x[g] + offset, 0.02, "X", transform=ax.get_xaxis_transform(),
                            ha="center", color=colors(i), fontsize=8, fontweight="bold")
                elif metric is _psnr_metric and r is not None and math.isinf(
                        (r.get("accuracy") or {}).get("psnr", 0.0)):
                    ax.text(x[g] + offset, PSNR_INF_BAR, "inf", ha="center", va="bottom",
                            color=colors(i), fontsize=6)
            vals, lo, hi = map(np.array, (vals, lo, hi))
            err = np.vstack([vals - lo, hi - vals])
            ax.bar(x + offset, vals, width, yerr=None if np.all(np.isnan(err)) else err,
                   capsize=1.5, label=m, color=colors(i))
        ax.set_xticks(x)
        ax.set_xticklabels(["%s\n%s" % (d, c) for d, c in groups], fontsize=7)
        if log and any(p.get_height() > 0 for p in ax.patches if np.isfinite(p.get_height())):
            ax.set_yscale("log")
        ax.set_ylabel(ylabel)
        ax.set_title("%s, %dx%d" % (title, size, size), fontsize=10)
        ax.grid(axis="y", alpha=0.3)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, fontsize=7, ncol=min(6, len(mappers)), loc="upper center",
               bbox_to_anchor=(0.5, 1.0), frameon=False)
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.3 / (3.6 * len(sizes))))
    path = os.path.join(out, fname)
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return os.path.relpath(path, out)


def _tile(results, out, ds, size, cam, sid, col, refs, by):
    """(image path or None, label) of one contact-sheet cell."""
    if col == "reference":
        ref_size = min(size, results["settings"]["reference_size"])
        ref = refs.get((ds, cam, ref_size))
        if ref and ref.get("status") == "ok":
            return os.path.join(out, ref["image"]), "%d px" % ref_size
        return None, ref.get("status", "missing") if ref else "missing"
    r = by.get((col, sid))
    if r is None:
        return None, ""
    if not r.get("accuracy_image"):
        return None, r["status"]
    a = r.get("accuracy") or {}
    label = ("%.1f dB" % a["psnr"]) if "psnr" in a else r["status"]
    if r["status"] != "ok":
        label = r["status"] + " " + label
    return os.path.join(out, r["accuracy_image"]), label


def contact_sheet(results, out, mappers):
    """One row per scene: the reference, then each mapper's accuracy image."""
    import numpy as np

    from ..images import read_image
    plt = _pyplot()
    refs = {(r["dataset"], r["camera"], r["size"]): r for r in results["references"]}
    by = {(r["mapper"], r["scene"]): r for r in results["rows"]}
    scenes = list(OrderedDict.fromkeys(
        (r["dataset"], r["size"], r["camera"], r["scene"]) for r in results["rows"]))
    cols = ["reference"] + mappers
    tile = 1.45
    fig_h = tile * len(scenes) + 0.5
    fig, axes = plt.subplots(len(scenes), len(cols), figsize=(tile * len(cols), fig_h),
                             squeeze=False)
    for i, (ds, size, cam, sid) in enumerate(scenes):
        for j, col in enumerate(cols):
            ax = axes[i, j]
            ax.set_xticks([])
            ax.set_yticks([])
            img, label = _tile(results, out, ds, size, cam, sid, col, refs, by)
            if img and os.path.exists(img):
                ax.imshow(np.clip(read_image(img)[..., :3], 0.0, 1.0))
            else:
                ax.imshow(np.full((8, 8, 3), 0.47))
                ax.text(0.5, 0.5, "\n".join(_wrap(label, 14)), ha="center", va="center",
                        fontsize=6, color="white", transform=ax.transAxes)
                label = ""
            ax.set_xlabel(label, fontsize=6, labelpad=1)
            if i == 0:
                ax.set_title(col, fontsize=7)
            if j == 0:
                ax.set_ylabel("%s\n%d %s" % (ds, size, cam), fontsize=6)
    fig.suptitle("First-camera images (at the reference size) and PSNR vs the exact "
                 "reference", fontsize=8, y=1 - 0.1 / fig_h)
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.3 / fig_h), pad=0.2, h_pad=0.3, w_pad=0.1)
    path = os.path.join(out, "contact_sheet.png")
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return os.path.relpath(path, out)


def _wrap(text, n):
    words, lines, cur = str(text).split(), [], ""
    for w in words:
        if cur and len(cur) + 1 + len(w) > n:
            lines.append(cur)
            cur = w
        else:
            cur = (cur + " " + w).strip()
    if cur:
        lines.append(cur)
    return lines[:4]
