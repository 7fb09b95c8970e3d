"""``tetvolume bench``: the quick benchmark runs to the end and its results.json
is complete (a row with a status for every mapper and scene, PSNR for every
successful row, GPU bytes per tet for our mappers); without a display it says
so once and fails.  Timings are never asserted: they depend on the machine and
its load."""

import itertools
import json
import math
import os
import subprocess
import sys

import pytest
from conftest import needs_display

from tetvolume import mappers
from tetvolume.bench import command, measure, report, runner, scenes, worker

STATUSES_OK = {"ok"}


def _run_bench(args, env_extra=None, timeout=600):
    env = os.environ.copy()
    env.update(env_extra or {})
    cmd = [sys.executable, "-m", "tetvolume.bench", *[str(a) for a in args]]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=env)


@pytest.fixture(scope="module")
def quick(data_dir, temp_dir):
    """The quick benchmark, run once: (results dict, output folder)."""
    if not os.environ.get("DISPLAY") and sys.platform == "linux":
        pytest.skip("the benchmark renders: run the tests under xvfb-run")
    out = temp_dir / "bench-quick"
    result = _run_bench(["--quick", "--data", data_dir, "--out", out, "--quiet"])
    assert result.returncode == 0, (result.returncode, result.stdout, result.stderr[-3000:])
    with open(out / "results.json") as f:
        return json.load(f), out


def _quick_scenes():
    d = command.QUICK_DEFAULTS
    return [scenes.scene_id(ds, size, cam)
            for ds in d["datasets"] for size in d["sizes"] for cam in scenes.CAMERAS]


@needs_display
def test_every_mapper_and_scene_has_a_row(quick):
    results, _ = quick
    rows = results["rows"]
    keys = [(r["mapper"], r["scene"]) for r in rows]
    assert len(keys) == len(set(keys)), "duplicate rows"
    expected = set(itertools.product(mappers.MAPPERS, _quick_scenes()))
    assert set(keys) == expected
    for r in rows:
        assert isinstance(r.get("status"), str) and r["status"], r
        if r["status"] != "ok":
            assert r.get("reason"), f"a {r['status']} row must say why: {r}"
    # The run itself describes what it ran on.
    assert results["machine"]["cpu_model"]
    assert results["machine"]["cores"] >= 1
    assert results["gl"].get("renderer"), results["gl"]
    assert results["gl"].get("version"), results["gl"]


@needs_display
def test_successful_rows_are_complete(quick):
    results, out = quick
    frames = command.QUICK_DEFAULTS["frames"]
    ok = [r for r in results["rows"] if r["status"] == "ok"]
    assert ok
    for r in ok:
        where = f"{r['mapper']} on {r['scene']}"
        acc = r.get("accuracy") or {}
        assert "psnr" in acc, f"no PSNR for {where}: {acc}"
        assert acc["psnr"] > 0, (where, acc)  # inf for identical images
        assert 0 <= acc["max_error"] <= 255, (where, acc)
        assert acc["compared_at"] == min(r["size"], command.QUICK_DEFAULTS["reference_size"])
        assert r["first_frame_ms"] is not None, where
        assert r["frame_stats"]["n"] == frames, where
        assert len(r["frame_ms"]) == frames, where
        assert (out / r["image"]).is_file(), where
        assert r["speedup_vs_vtk_pt"] is not None or any(
            b["mapper"] == report.BASELINE_MAPPER and b["scene"] == r["scene"]
            and b["status"] != "ok" for b in results["rows"]), where
    for ref in results["references"]:
        assert ref["status"] == "ok", ref
        assert (out / ref["image"]).is_file()


@needs_display
def test_our_mappers_render_and_report_memory(quick):
    results, _ = quick
    for name, info in results["mappers"].items():
        if not info["ours"] or not info["available"]:
            continue
        rows = [r for r in results["rows"] if r["mapper"] == name]
        assert rows
        for r in rows:
            assert r["status"] == "ok", r
            assert r["gpu_bytes_per_tet"] > 0, r
            assert r["gpu_bytes"] > 0, r
            assert r["bytes_uploaded_per_frame"]["n"] == command.QUICK_DEFAULTS["frames"]
    # The ray caster is always built.
    assert results["mappers"]["raycast"]["available"]
    # VTK's mappers are not instrumented: n/a, not a made-up number.
    for r in results["rows"]:
        if not mappers.MAPPERS[r["mapper"]].ours:
            assert r.get("gpu_bytes_per_tet") is None
            assert r.get("bytes_uploaded_per_frame") is None


@needs_display
def test_sorts_are_graded(quick):
    results, _ = quick
    for r in results["rows"]:
        if r["status"] != "ok" or r["mapper"] not in ("vtk-pt", "vtk-pt-mpvonc", "projection"):
            continue
        s = r["sort"]
        assert "error" not in s, s
        assert isinstance(s["order_violations"], int) and s["order_violations"] >= 0, s
        assert s["sort_ms"]["n"] >= 1, s
        if r["mapper"] == "vtk-pt":
            assert s["sort_class"] == "vtkCellCenterDepthSort"
        else:
            assert s["sort_class"] == "vtkMPVONCVisibilitySort"
            assert s["sort_internal_ms"]["n"] == command.QUICK_DEFAULTS["frames"]


@needs_display
def test_report_and_plots_are_written(quick):
    results, out = quick
    text = (out / "BENCHMARKS.md").read_text()
    assert results["gl"]["renderer"] in text
    assert "| size | camera | mapper | status |" in text
    for name in ("frame_times.png", "psnr.png", "contact_sheet.png"):
        assert (out / name).stat().st_size > 1000, name
    assert set(results["plots"]) == {"frame_times", "psnr", "contact_sheet"}


@needs_display
def test_a_crash_or_a_hang_becomes_a_row(data_dir, temp_dir):
    if not os.environ.get("DISPLAY") and sys.platform == "linux":
        pytest.skip("the benchmark renders: run the tests under xvfb-run")
    out = temp_dir / "bench-faults"
    fault = "segv:raycast:tetra-64-parallel,hang:raycast:tetra-64-closeup"
    result = _run_bench(["--data", data_dir, "--out", out, "--datasets", "tetra", "--sizes",
                         "64", "--mappers", "raycast", "--frames", "1", "--timeout", "8",
                         "--no-plots", "--quiet"], {worker.FAULT_ENV: fault})
    assert result.returncode == 0, (result.stdout, result.stderr[-3000:])
    with open(out / "results.json") as f:
        rows = {r["camera"]: r for r in json.load(f)["rows"]}
    assert rows["oblique"]["status"] == "ok"
    assert rows["parallel"]["status"] == "crashed (SIGSEGV)"
    assert rows["closeup"]["status"] == "timeout"
    assert "psnr" in rows["oblique"]["accuracy"]


@pytest.mark.skipif(sys.platform != "linux", reason="X displays are a Linux matter here")
def test_no_display_is_said_once_with_the_fix(data_dir, tmp_path):
    """With DISPLAY removed the benchmark either renders (a headless window) or
    stops at once with one line that says how to get a display, and fails:
    never a row per scene saying "error (X display)"."""
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    for mode in ([], ["--interleaved"]):
        out = tmp_path / ("out" + "".join(mode))
        cmd = [sys.executable, "-m", "tetvolume", "bench", *mode, "--quick", "--data",
               str(data_dir), "--out", str(out), "--datasets", "tetra", "--mappers", "raycast",
               "--frames", "1"]
        result = subprocess.run(cmd, capture_output=True, text=True, timeout=300, env=env)
        assert "error (X display)" not in result.stdout + result.stderr
        if result.returncode == 0:  # a window without X: it rendered
            assert (out / ("interleaved.json" if mode else "results.json")).is_file()
            continue
        assert result.returncode == 1, (result.returncode, result.stderr[-2000:])
        lines = [line for line in result.stderr.splitlines() if "Axes3D" not in line
                 and "warnings.warn" not in line]
        assert len(lines) == 1, result.stderr
        assert lines[0].startswith("tetvolume bench: error: no OpenGL window can be opened: "
                                   "there is no X display (DISPLAY is not set)"), lines[0]
        assert "xvfb-run -a" in lines[0] and "--datasets tetra" in lines[0], lines[0]
        assert not (out / "results.json").exists()


def test_a_lost_display_is_one_error(tmp_path):
    """The display probe: a child that finds no X display (simulated) is one
    DisplayError naming the fix, whatever DISPLAY says."""
    r = runner.Runner(str(tmp_path), 60.0, verbose=False)
    r.env[worker.FAULT_ENV] = "nox:glinfo:glinfo"
    with pytest.raises(runner.DisplayError, match="xvfb-run -a .*tetvolume bench --quick"):
        runner.probe_display(r, ["--quick"])


@needs_display
def test_a_display_lost_during_the_run_is_one_error(data_dir, temp_dir):
    """A child that loses its X display (simulated) is retried twice; then the
    task's and the later tasks' rows say so and the run ends with one error."""
    out = temp_dir / "bench-lost-display"
    result = _run_bench(["--data", data_dir, "--out", out, "--datasets", "tetra", "--sizes",
                         "64", "--mappers", "raycast,vtk-pt", "--frames", "1", "--no-plots",
                         "--quiet"], {worker.FAULT_ENV: "nox:raycast:tetra-64-parallel"})
    assert result.returncode == 1, (result.stdout, result.stderr[-3000:])
    lines = [line for line in result.stderr.splitlines() if "Axes3D" not in line
             and "warnings.warn" not in line]
    assert len(lines) == 1 and "the X display was lost during the run" in lines[0], lines
    assert "xvfb-run -a" in lines[0], lines[0]
    with open(out / "results.json") as f:
        rows = {(r["mapper"], r["camera"]): r["status"] for r in json.load(f)["rows"]}
    assert rows == {("raycast", "oblique"): "ok", ("raycast", "parallel"): "error (X display)",
                    ("raycast", "closeup"): "error (X display)",
                    ("vtk-pt", "oblique"): "error (X display)",
                    ("vtk-pt", "parallel"): "error (X display)",
                    ("vtk-pt", "closeup"): "error (X display)"}


# --- no rendering -----------------------------------------------------------------

def _png(path, rgb):
    from tetvolume.images import write_image
    write_image(str(path), rgb)
    return str(path)


def test_accuracy_is_images_compare(tmp_path):
    import numpy as np
    a = np.zeros((4, 4, 3), np.uint8)
    b = a.copy()
    b[0, 0, 0] = 255
    same = report.accuracy(_png(tmp_path / "a.png", a), _png(tmp_path / "a2.png", a))
    assert same == dict(psnr=math.inf, max_error=0.0, rmse=0.0, compared_at=4)
    e = report.accuracy(_png(tmp_path / "a.png", a), _png(tmp_path / "b.png", b))
    assert e["max_error"] == 255 and e["compared_at"] == 4
    assert abs(e["psnr"] - 10 * math.log10(48)) < 1e-5
    assert abs(e["rmse"] - 255 / math.sqrt(48)) < 1e-4


def test_identical_images_print_as_inf():
    s = measure.summarize([math.inf, 90.0, math.inf])
    assert (s["median"], s["min"], s["max"], s["q3"]) == (math.inf, 90.0, math.inf, math.inf)
    assert json.loads(json.dumps(s))["median"] == math.inf  # results.json keeps it
    row = dict(dataset="tetra", size=64, camera="oblique", mapper="raycast", status="ok",
               accuracy=dict(psnr=math.inf, max_error=0.0, compared_at=64))
    line = report.table_rows(dict(rows=[row]), "tetra")[0]
    assert "| inf |" in line and "99" not in line, line
    assert report.fmt(math.inf) == "inf" and report.fmt(None) == "n/a"


def test_parse_capabilities():
    text = ("OpenGL vendor string:  Mesa/X.org\nOpenGL renderer string:  llvmpipe (LLVM 15)\n"
            "OpenGL version string:  4.5 (Core Profile) Mesa 22.3.6\n")
    assert measure.parse_capabilities(text) == dict(
        vendor="Mesa/X.org", renderer="llvmpipe (LLVM 15)",
        version="4.5 (Core Profile) Mesa 22.3.6")


def test_summarize():
    s = measure.summarize([3.0, 1.0, 2.0, None])
    assert (s["median"], s["min"], s["max"], s["n"]) == (2.0, 1.0, 3.0, 3)
    assert (s["q1"], s["q3"]) == (1.5, 2.5)
    assert measure.summarize([])["median"] is None


def test_skip_rules():
    assert scenes.skip_reason("vtk-zsweep", "lox", 512)
    assert scenes.skip_reason("vtk-bunyk", "post", 1024)
    assert scenes.skip_reason("vtk-bunyk", "post", 512) is None
    assert scenes.skip_reason("raycast", "lox", 1024) is None
    assert scenes.skip_reason("vtk-zsweep", "lox", 1024, no_skip=True) is None
    assert {rule["mapper"] for rule in scenes.SKIP_RULES} <= set(mappers.MAPPERS)


def test_one_naming_of_the_mappers(data_dir):
    """render's methods are the registry's names; the bench takes those, and
    its old names on the command line."""
    from tetvolume import render
    assert set(render.METHODS) <= set(mappers.MAPPERS)
    assert list(render.METHODS) == ["raycast", "projection", "vtk-pt", "vtk-zsweep"]
    for name in render.METHODS:
        assert render.mapper_class(name) is mappers.mapper_class(name)
    args = command.build_parser().parse_args(
        ["--data", str(data_dir), "--quick", "--mappers", "cellproj,zsweep,bunyk,raycast"])
    assert command.config(args)["mappers"] == ["projection", "vtk-zsweep", "vtk-bunyk",
                                               "raycast"]
    args = command.build_parser().parse_args(["--data", str(data_dir), "--mappers", "nosuch"])
    with pytest.raises(Exception, match="unknown mapper: nosuch .*projection, vtk-pt"):
        command.config(args)


def test_new_mapper_sets_up_what_the_bench_measures():
    for name, info in mappers.MAPPERS.items():
        mapper, sort = mappers.new_mapper(name)
        assert isinstance(mapper, mappers.mapper_class(name)), name
        if name == "vtk-pt-mpvonc" or name == "projection":
            assert sort.GetClassName() == "vtkMPVONCVisibilitySort", name
        elif name == "vtk-pt":
            assert sort.GetClassName() == "vtkCellCenterDepthSort"
        else:
            assert sort is None, name
        if info.cpu:
            assert mapper.GetRayIntegrator().GetClassName() == \
                "vtkUnstructuredGridPartialPreIntegration"
            assert not mapper.GetAutoAdjustSampleDistances()


def test_the_bench_loads_the_tests_datasets(data_dir):
    """scenes.load_dataset (over tetvolume.readers): tets only, the named array active."""
    for name in ("post", "tetra", "lox"):
        data = scenes.load_dataset(str(data_dir), name)
        assert data.GetNumberOfCells() == scenes.KNOWN_TETS[name]
        assert data.GetPointData().GetScalars().GetName() == scenes.DATASETS[name]["array"]
        assert data.IsHomogeneous() and data.GetCellType(0) == 10  # VTK_TETRA


def test_no_import_cycle():
    """Each module of the package imports only modules below it (none imports
    interleave or command back)."""
    import ast
    import tetvolume.bench as pkg
    folder = os.path.dirname(pkg.__file__)
    graph = {}
    for name in os.listdir(folder):
        if name.endswith(".py"):
            tree = ast.parse(open(os.path.join(folder, name)).read())
            graph[name[:-3]] = {(node.module or "").split(".")[0] or
                                next(a.name for a in node.names)
                                for node in ast.walk(tree)
                                if isinstance(node, ast.ImportFrom) and node.level == 1}
    def reach(start, seen):
        for dep in graph.get(start, ()):
            if dep not in seen:
                seen.add(dep)
                reach(dep, seen)
        return seen
    for mod in graph:
        if mod not in ("__init__", "__main__"):
            assert mod not in reach(mod, set()), mod


def test_bad_arguments_say_so(data_dir, tmp_path):
    result = _run_bench(["--data", data_dir, "--out", tmp_path, "--datasets", "nosuch"])
    assert result.returncode == 1
    assert "unknown dataset: nosuch" in result.stderr, result.stderr
    assert "Traceback" not in result.stderr
    result = _run_bench(["--data", tmp_path, "--out", tmp_path, "--quick"])
    assert result.returncode == 1
    assert "not found" in result.stderr, result.stderr


def test_help_through_the_cli():
    result = subprocess.run([sys.executable, "-m", "tetvolume", "bench", "--help"],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    assert "--quick" in result.stdout


@needs_display
def test_report_only_rewrites_the_tables(quick):
    results, out = quick
    md = out / "BENCHMARKS.md"
    md.unlink()
    result = _run_bench(["--out", out, "--report-only", "--no-plots"])
    assert result.returncode == 0, result.stderr
    assert "| size | camera | mapper | status |" in md.read_text()


@needs_display
def test_interleaved_times_every_mapper_in_every_scene(data_dir, temp_dir):
    """--interleaved: one process and window, each orbit position drawn by
    every mapper in turn; a row with a frame time per mapper and scene."""
    out = temp_dir / "bench-interleaved"
    result = _run_bench(["--interleaved", "--data", data_dir, "--out", out, "--quiet",
                         "--datasets", "post", "--sizes", "64", "--frames", "2",
                         "--mappers", "raycast,projection,vtk-pt,vtk-zsweep"], timeout=300)
    assert result.returncode == 0, (result.stdout, result.stderr[-3000:])
    with open(out / "interleaved.json") as f:
        results = json.load(f)
    done = [(s["dataset"], s["size"], s["camera"]) for s in results["scenes"]]
    assert done == [("post", 64, c) for c in scenes.CAMERAS]
    for s in results["scenes"]:
        # The CPU mappers are left out (seconds per frame each).
        assert list(s["mappers"]) == ["raycast", "projection", "vtk-pt"]
        for m in s["mappers"].values():
            assert len(m["frame_ms"]) == 2 and all(t > 0 for t in m["frame_ms"])
            assert m["median_ms"] > 0 and m["first_ms"] > 0
    text = (out / "INTERLEAVED.md").read_text()
    assert "| raycast |" in text and "x VTK PT" in text
