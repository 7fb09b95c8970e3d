"""The full benchmark run: which tasks, in what order, within the time budget,
and the rows, report and plots that come out.

A task is the reference of a dataset or one mapper on a dataset at one size
(its scenes: the cameras), each in its own child process(es) (:mod:`.runner`).
They run in this order: references and the GPU-side mappers at the sizes up
to BUDGET_SMALL_SIZE, then the CPU mappers there, then the larger sizes from
the smallest mesh up, so that a time budget cuts the most expensive scenes,
not the headline ones.  A task that would overrun the budget, judged from the
same mapper and dataset at a smaller size, becomes ``skipped (time budget)``
rows that say so.
"""

import datetime
import json
import os
import time
from collections import OrderedDict

from .. import mappers
from . import report
from .measure import machine_info
from .runner import MIN_TIMEOUT, DisplayError, Runner, display_fix, probe_display
from .scenes import CAMERAS, DATASETS, KNOWN_TETS, TRANSFER_FUNCTIONS, scene_id, skip_reason

SCHEMA_VERSION = 1


def plan(cfg, data_dir):
    """(tasks, rows decided without running: {(mapper, scene id): row})."""
    small = [z for z in cfg["sizes"] if z <= report.BUDGET_SMALL_SIZE]
    large = [z for z in cfg["sizes"] if z > report.BUDGET_SMALL_SIZE]
    by_tets = sorted(cfg["datasets"], key=lambda d: KNOWN_TETS.get(d, 0))
    cpu = lambda m: mappers.MAPPERS[m].cpu  # noqa: E731
    tasks, pre_rows = [], {}
    ref_sizes = sorted({min(z, cfg["reference_size"]) for z in cfg["sizes"]})
    for phase, (dsets, sizes, which) in enumerate([
            (cfg["datasets"], small, lambda m: not cpu(m)),
            (by_tets, small, cpu),
            (by_tets, large, lambda m: True)]):
        for ds in dsets:
            if phase == 0:
                tasks.append(dict(key=(ds, "reference", 0), spec=dict(
                    kind="reference", mapper="reference", dataset=ds, data_dir=data_dir,
                    scenes=[dict(id=scene_id(ds, r, c), size=r, camera=c)
                            for r in ref_sizes for c in cfg["cameras"]])))
            for size in sizes:
                for m in filter(which, cfg["mappers"]):
                    scenes = []
                    for c in cfg["cameras"]:
                        sid = scene_id(ds, size, c)
                        why = skip_reason(m, ds, size, cfg["no_skip"])
                        if why:
                            pre_rows[(m, sid)] = dict(mapper=m, dataset=ds, size=size, camera=c,
                                                      scene=sid, status="skipped", reason=why)
                            continue
                        scenes.append(dict(id=sid, size=size, camera=c,
                                           ref_size=min(size, cfg["reference_size"])))
                    if scenes:
                        tasks.append(dict(key=(ds, m, size), spec=dict(
                            kind="mapper", mapper=m, dataset=ds, data_dir=data_dir,
                            frames=cfg["frames"], scenes=scenes)))
    return tasks, pre_rows


class _Budget:
    """Runs the tasks, skipping those that would overrun the time budget."""

    def __init__(self, runner, minutes):
        self.runner, self.minutes = runner, minutes
        self.done, self.walls = {}, {}
        self.t_start = time.monotonic()

    def estimate(self, key):
        """Seconds a (dataset, mapper, size) task should take, from a finished
        task of the same mapper and dataset (scaled by pixel count), or None."""
        ds, m, size = key
        est = None
        for k, w in self.walls.items():
            if k[0] != ds or k[1] != m or not k[2]:
                continue
            scenes = sum(r.get("scene_seconds", 0.0) for r in self.done[k][1].values())
            # Start-up and warm-up as they were; the scenes scaled by pixel count
            # (an upper bound for the geometry-bound mappers).
            e = max(0.0, w - scenes) + scenes * (float(size) / k[2]) ** 2
            est = e if est is None else max(est, e)
        return est

    def _skip(self, key, spec, reason, log, status="skipped"):
        self.done[key] = ([], {sc["id"]: dict(status=status, reason=reason)
                               for sc in spec["scenes"]})
        self.runner.log(log)

    def run_task(self, task):
        key, spec = task["key"], task["spec"]
        if self.runner.display_lost and key[1] != "reference":
            self._skip(key, spec, "not run: the X display was lost earlier in the run",
                       "%s / %s / %s: not run (no X display)" % (key[0], key[1], key[2]),
                       status="error (X display)")
            return
        if self.minutes and key[1] != "reference":
            est = self.estimate(key)
            left = self.minutes * 60.0 - (time.monotonic() - self.t_start)
            if left <= 0 or (est is not None and est > left):
                est = est or 0.0
                why = ("skipped (time budget): about %.0f s expected (from the %s task of this "
                       "mapper and dataset, scaled by pixel count), %.0f s of the %g-minute "
                       "budget left; --budget-minutes 0 runs everything"
                       % (est, "/".join("%dpx" % k[2] for k in self.walls
                                       if k[0] == key[0] and k[1] == key[1] and k[2]),
                          max(0.0, left), self.minutes))
                self._skip(key, spec, why, "%s / %s / %s: skipped (time budget: %.0f s "
                           "expected, %.0f s left)" % (key[0], key[1], key[2] or "-", est,
                                                       max(0.0, left)))
                return
        self.runner.log("%s / %s%s: %d scene(s)" % (key[0], key[1],
                                                    " / %d px" % key[2] if key[2] else "",
                                                    len(spec["scenes"])))
        t0 = time.monotonic()
        tag = "%s-%s" % (key[0], key[1]) + ("-%d" % key[2] if key[2] else "")
        self.done[key] = self.runner.run(spec, tag)
        self.walls[key] = time.monotonic() - t0


def _collect(results, cfg, tasks, pre_rows, done):
    """The datasets' facts, the reference rows and one row per (mapper, scene)."""
    rows = []
    for ds in cfg["datasets"]:
        events, refs = done.get((ds, "reference", 0), ([], {}))
        loaded = next((e for e in events if e.get("event") == "loaded"), None)
        results["datasets"][ds] = dict(DATASETS[ds], transfer_function=TRANSFER_FUNCTIONS[ds])
        if loaded:
            results["datasets"][ds].update(points=loaded["points"], tets=loaded["cells"],
                                           scalar_name=loaded["scalars"],
                                           scalar_range=loaded["range"],
                                           nonfinite_scalars=loaded["nan_scalars"],
                                           load_seconds=loaded["seconds"])
        for task in tasks:
            if task["key"] == (ds, "reference", 0):
                for sc in task["spec"]["scenes"]:
                    results["references"].append(dict(
                        refs.get(sc["id"], dict(status="error", reason="no result")),
                        dataset=ds, camera=sc["camera"], size=sc["size"]))
        for m in cfg["mappers"]:
            for size in cfg["sizes"]:
                events, got = done.get((ds, m, size), ([], {}))
                cold = next((e for e in events if e.get("event") == "warmup"
                             and e.get("ms") is not None), None)
                for c in cfg["cameras"]:
                    sid = scene_id(ds, size, c)
                    if (m, sid) in pre_rows:
                        rows.append(pre_rows[(m, sid)])
                        continue
                    row = dict(mapper=m, dataset=ds, size=size, camera=c, scene=sid)
                    row.update(got.get(sid, dict(status="error", reason="no result")))
                    if cold and row["status"] != "skipped":
                        row["cold_start_ms"] = cold["ms"]
                    rows.append(row)
    return rows


def run(args, cfg, argv):
    """The full benchmark of cfg into args.out; returns the exit status."""
    from .plots import write_plots
    wall0 = time.time()
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)
    runner = Runner(out, cfg["timeout"], verbose=not args.quiet,
                    min_timeout=min(cfg.get("min_timeout", MIN_TIMEOUT), cfg["timeout"]))
    data_dir = os.path.abspath(args.data)
    started = datetime.datetime.now().astimezone()
    results = OrderedDict(schema=SCHEMA_VERSION, generated=started.isoformat(timespec="seconds"),
                          command=["tetvolume", "bench"] + list(argv),
                          settings=dict(cfg, data=data_dir, out=out), machine=machine_info())
    results["method"] = report.METHOD
    runner.log("tetvolume bench: %s -> %s" % (", ".join(cfg["datasets"]), out))
    results["gl"] = probe_display(runner, argv)
    os.makedirs(runner.images, exist_ok=True)
    runner.log("  GL: %s | %s | %s" % (results["gl"].get("vendor"),
                                       results["gl"].get("renderer"),
                                       results["gl"].get("version")))
    results["mappers"] = OrderedDict(
        (m, dict(title=mappers.MAPPERS[m].title, ours=mappers.MAPPERS[m].ours,
                 classes=mappers.MAPPERS[m].classes, available=True)) for m in cfg["mappers"])
    results["cameras"] = OrderedDict((c, CAMERAS[c]) for c in cfg["cameras"])
    results["datasets"] = OrderedDict()
    results["references"] = []

    tasks, pre_rows = plan(cfg, data_dir)
    budget = _Budget(runner, cfg.get("budget_minutes"))
    if cfg["jobs"] > 1:
        from concurrent.futures import ThreadPoolExecutor
        with ThreadPoolExecutor(max_workers=cfg["jobs"]) as pool:
            list(pool.map(budget.run_task, tasks))
    else:
        for t in tasks:
            budget.run_task(t)
    rows = _collect(results, cfg, tasks, pre_rows, budget.done)
    results["task_seconds"] = ["%s %s %s: %.1f" % (k[0], k[1], k[2] or "", w)
                               for k, w in budget.walls.items()]

    report.add_accuracy(rows, results["references"], out)
    report.add_ratios(rows)
    results["rows"] = rows
    results["summary"] = report.summary(rows, cfg)
    plots = {}
    if not args.no_plots:
        try:
            plots = write_plots(results, out)
        except Exception as exc:  # noqa: BLE001 - tables and JSON still come out
            plots = dict(error="%s: %s" % (type(exc).__name__, exc))
            runner.log("  plots failed: %s" % plots["error"])
    results["plots"] = plots
    results["wall_seconds"] = time.time() - wall0
    write_results(out, results)
    n_ok = sum(1 for r in rows if r["status"] == "ok")
    runner.log("done in %.0f s: %d of %d rows ok; %s" % (
        results["wall_seconds"], n_ok, len(rows), os.path.join(out, "BENCHMARKS.md")))
    if runner.display_lost:
        raise DisplayError("the X display was lost during the run; the rows after it were not "
                           "run (results so far in %s); %s" % (out, display_fix(argv)))
    return 0 if n_ok > 0 else 1


def write_results(out, results):
    with open(os.path.join(out, "results.json"), "w") as f:
        json.dump(results, f, indent=1)
    with open(os.path.join(out, "BENCHMARKS.md"), "w") as f:
        f.write(report.markdown_report(results))


def report_only(out, plots):
    """Rewrite BENCHMARKS.md (and the plots) from the results.json in out."""
    from ..errors import InputError
    from .plots import write_plots
    path = os.path.join(out, "results.json")
    if not os.path.isfile(path):
        raise InputError("no %s to report on" % path)
    with open(path) as f:
        results = json.load(f, object_pairs_hook=OrderedDict)
    results["summary"] = report.summary(results["rows"], results["settings"])
    if plots:
        results["plots"] = write_plots(results, out)
        with open(path, "w") as f:
            json.dump(results, f, indent=1)
    with open(os.path.join(out, "BENCHMARKS.md"), "w") as f:
        f.write(report.markdown_report(results))
    print("rewrote %s" % os.path.join(out, "BENCHMARKS.md"))
    return 0
