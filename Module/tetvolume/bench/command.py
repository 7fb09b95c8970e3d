"""``tetvolume bench``'s options, and what each kind of run starts."""

import argparse
import os

from .. import mappers
from ..errors import TetVolumeError
from .runner import MIN_TIMEOUT, TIMEOUT_FACTOR
from .scenes import CAMERAS, DATASETS, QUICK_DATASETS, dataset_files

FULL_DEFAULTS = dict(datasets=list(DATASETS), sizes=[512, 1024], frames=8, timeout=420.0,
                     reference_size=512, jobs=1, budget_minutes=25.0, min_timeout=MIN_TIMEOUT)
# Quick runs check completeness, not speed: two children at a time.
QUICK_DEFAULTS = dict(datasets=QUICK_DATASETS, sizes=[256], frames=3, timeout=20.0,
                      reference_size=256, jobs=2, budget_minutes=0, min_timeout=10.0)


def build_parser():
    p = argparse.ArgumentParser(
        prog="tetvolume bench",
        description="Benchmark the TetVolume mappers against VTK's unstructured-grid "
                    "mappers: frame times, GPU memory, sort quality and accuracy against "
                    "the exact CPU reference.",
        epilog="It needs a window: on a machine without a display run it under Xvfb "
               "(xvfb-run -a -s '-screen 0 1280x1024x24 -noreset' tetvolume bench ...).")
    p.add_argument("--data", default=os.environ.get("TETVOLUME_DATA_DIR", "Data"),
                   help="the Data folder (default: $TETVOLUME_DATA_DIR or ./Data)")
    p.add_argument("--out", default=os.path.join("out", "bench"), help="output folder")
    p.add_argument("--quick", action="store_true",
                   help="CI-sized: post and tetraMesh only, 256x256, 3 orbit frames")
    p.add_argument("--datasets", help="comma-separated, from: " + ", ".join(DATASETS))
    p.add_argument("--sizes", help="comma-separated window sizes in pixels (square)")
    p.add_argument("--cameras", help="comma-separated, from: " + ", ".join(CAMERAS))
    p.add_argument("--mappers", help="comma-separated, from: " + ", ".join(mappers.MAPPERS)
                   + " (as 'tetvolume render --method' names them)")
    p.add_argument("--frames", type=int, help="orbit frames after the first (default 8, "
                   "quick 3)")
    p.add_argument("--timeout", type=float, help="seconds a child may go without progress "
                   "(a frame) before it is killed (default 420, quick 20; once the mapper drew "
                   "a frame of the dataset: at most %g x its slowest frame, scaled by pixel "
                   "count, at least %g s, quick 10 s)" % (TIMEOUT_FACTOR, MIN_TIMEOUT))
    p.add_argument("--reference-size", type=int, help="largest size the CPU reference is "
                   "rendered at (default 512, quick 256)")
    p.add_argument("--budget-minutes", type=float,
                   help="time budget of the run (default 25, quick: none; 0: none): a task "
                        "(a mapper on a dataset at one size) that would not finish within "
                        "it, judged from the same mapper and dataset at a smaller size, is "
                        "skipped and says so; sizes up to 512 run first")
    p.add_argument("--jobs", type=int, help="child processes at a time (default 1; quick 2); "
                   "more than 1 disturbs the timings")
    p.add_argument("--no-skip", action="store_true", help="also run the scenes SKIP_RULES "
                   "leaves out (slow CPU mappers on large meshes and windows)")
    p.add_argument("--no-plots", action="store_true", help="no PNG plots or contact sheet")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress output")
    p.add_argument("--report-only", action="store_true",
                   help="render nothing: rewrite BENCHMARKS.md and the plots from the "
                        "results.json already in --out")
    p.add_argument("--interleaved", action="store_true",
                   help="only frame times, every orbit position drawn by each mapper in "
                        "turn in one process and window, so that the ratios hold on a "
                        "machine whose load drifts (writes OUT/INTERLEAVED.md; the CPU "
                        "mappers are left out)")
    p.add_argument("--worker", help=argparse.SUPPRESS)
    return p


def parse_list(text, allowed, what, aliases=None):
    """Comma-separated names, each one of allowed (or an alias of one)."""
    aliases = aliases or {}
    items = [aliases.get(x, x) for x in (x.strip() for x in text.split(",")) if x]
    bad = [x for x in items if x not in allowed]
    if bad:
        raise TetVolumeError("unknown %s: %s (choose from %s)"
                             % (what, ", ".join(bad), ", ".join(allowed)))
    return items


def _at_least(value, low, message):
    if value is not None and value < low:
        raise TetVolumeError(message)
    return value


def config(args):
    """The run's settings: the defaults of a full or quick run, then the options."""
    cfg = dict(QUICK_DEFAULTS if args.quick else FULL_DEFAULTS)
    if args.datasets:
        cfg["datasets"] = parse_list(args.datasets, list(DATASETS), "dataset")
    if args.sizes:
        try:
            cfg["sizes"] = [int(x) for x in args.sizes.split(",") if x.strip()]
        except ValueError:
            raise TetVolumeError("--sizes wants integers, e.g. 512,1024") from None
        if not cfg["sizes"] or min(cfg["sizes"]) < 8 or max(cfg["sizes"]) > 4096:
            raise TetVolumeError("--sizes: each size must be 8 to 4096 pixels")
    cfg["cameras"] = (parse_list(args.cameras, list(CAMERAS), "camera") if args.cameras
                      else list(CAMERAS))
    cfg["mappers"] = (parse_list(args.mappers, list(mappers.MAPPERS), "mapper",
                                 mappers.OLD_BENCH_NAMES) if args.mappers
                      else list(mappers.MAPPERS))
    if args.frames is not None:
        cfg["frames"] = _at_least(args.frames, 1, "--frames must be at least 1")
    if args.timeout is not None:
        if args.timeout <= 0:
            raise TetVolumeError("--timeout must be positive")
        cfg["timeout"] = args.timeout
    if args.reference_size is not None:
        cfg["reference_size"] = _at_least(args.reference_size, 8,
                                          "--reference-size must be at least 8")
    if args.budget_minutes is not None:
        cfg["budget_minutes"] = _at_least(args.budget_minutes, 0, "--budget-minutes must be "
                                          "0 (none) or positive")
    if args.jobs is not None:
        cfg["jobs"] = _at_least(args.jobs, 1, "--jobs must be at least 1")
    cfg["no_skip"] = bool(args.no_skip)
    cfg["quick"] = bool(args.quick)
    for name in cfg["datasets"]:
        dataset_files(args.data, name)
    return cfg


def main(argv):
    """``tetvolume bench ARGS`` (argv without the program name); the exit status."""
    argv = list(argv)
    args = build_parser().parse_args(argv)
    if args.worker:
        from . import worker
        return worker.main(args.worker)
    if args.report_only:
        from .schedule import report_only
        return report_only(os.path.abspath(args.out), not args.no_plots)
    cfg = config(args)
    if args.interleaved:
        from . import interleave
        return interleave.main(args, cfg, argv)
    from . import schedule
    return schedule.run(args, cfg, argv)
