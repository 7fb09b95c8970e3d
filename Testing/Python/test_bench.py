"""``tetvolume bench``: the quick benchmark runs to the end and its results.json
is complete (a row with a status for every mapper and scene, PSNR for every
successful row, GPU bytes per tet for our mappers).  Timings are never
asserted: they depend on the machine and its load."""

import itertools
import json
import math
import os
import subprocess
import sys

import pytest
from conftest import needs_display

from tetvolume import bench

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
    d = bench.QUICK_DEFAULTS
    return [bench.scene_id(ds, size, cam)
            for ds in d["datasets"] for size in d["sizes"] for cam in bench.CAMERAS]


@needs_display
def test_every_mapper_and_scene_has_a_row(quick):
    results, _ = quick
    rows = results["rows"]
    keys = [(r["mapper"], r["scene"]) for r in rows]
    assert len(keys) == len(set(keys)), "duplicate rows"
    expected = set(itertools.product(bench.MAPPERS, _quick_scenes()))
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
    frames = bench.QUICK_DEFAULTS["frames"]
    ok = [r for r in results["rows"] if r["status"] == "ok"]
    assert ok
    for r in ok:
        where = f"{r['mapper']} on {r['scene']}"
        acc = r.get("accuracy") or {}
        assert "psnr" in acc, f"no PSNR for {where}: {acc}"
        assert math.isfinite(acc["psnr"]) and acc["psnr"] > 0, (where, acc)
        assert 0 <= acc["max_error"] <= 255, (where, acc)
        assert acc["compared_at"] == min(r["size"], bench.QUICK_DEFAULTS["reference_size"])
        assert r["first_frame_ms"] is not None, where
        assert r["frame_stats"]["n"] == frames, where
        assert len(r["frame_ms"]) == frames, where
        assert (out / r["image"]).is_file(), where
        assert r["speedup_vs_vtk_pt"] is not None or any(
            b["mapper"] == bench.BASELINE_MAPPER and b["scene"] == r["scene"]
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
            assert r["bytes_uploaded_per_frame"]["n"] == bench.QUICK_DEFAULTS["frames"]
    # The ray caster is always built.
    assert results["mappers"]["raycast"]["available"]
    # VTK's mappers are not instrumented: n/a, not a made-up number.
    for r in results["rows"]:
        if not bench.MAPPERS[r["mapper"]]["ours"]:
            assert r.get("gpu_bytes_per_tet") is None
            assert r.get("bytes_uploaded_per_frame") is None


@needs_display
def test_sorts_are_graded(quick):
    results, _ = quick
    for r in results["rows"]:
        if r["status"] != "ok" or r["mapper"] not in ("vtk-pt", "vtk-pt-mpvonc", "cellproj"):
            continue
        s = r["sort"]
        assert "error" not in s, s
        assert isinstance(s["order_violations"], int) and s["order_violations"] >= 0, s
        assert s["sort_ms"]["n"] >= 1, s
        if r["mapper"] == "vtk-pt":
            assert s["sort_class"] == "vtkCellCenterDepthSort"
        else:
            assert s["sort_class"] == "vtkMPVONCVisibilitySort"
            assert s["sort_internal_ms"]["n"] == bench.QUICK_DEFAULTS["frames"]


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
                         "--no-plots", "--quiet"], {bench.FAULT_ENV: fault})
    assert result.returncode == 0, (result.stdout, result.stderr[-3000:])
    with open(out / "results.json") as f:
        rows = {r["camera"]: r for r in json.load(f)["rows"]}
    assert rows["oblique"]["status"] == "ok"
    assert rows["parallel"]["status"] == "crashed (SIGSEGV)"
    assert rows["closeup"]["status"] == "timeout"
    assert "psnr" in rows["oblique"]["accuracy"]


# --- no rendering -----------------------------------------------------------------

def test_compare_rgb():
    import numpy as np
    a = np.zeros((4, 4, 3), np.uint8)
    assert bench.compare_rgb(a, a)["psnr"] == 99.0
    b = a.copy()
    b[0, 0, 0] = 255
    e = bench.compare_rgb(a, b)
    assert e["max_error"] == 255
    assert abs(e["psnr"] - 10 * math.log10(48)) < 1e-9


def test_parse_capabilities():
    text = ("OpenGL vendor string:  Mesa/X.org\nOpenGL renderer string:  llvmpipe (LLVM 15)\n"
            "OpenGL version string:  4.5 (Core Profile) Mesa 22.3.6\n")
    assert bench.parse_capabilities(text) == dict(
        vendor="Mesa/X.org", renderer="llvmpipe (LLVM 15)",
        version="4.5 (Core Profile) Mesa 22.3.6")


def test_summarize():
    s = bench.summarize([3.0, 1.0, 2.0, None])
    assert (s["median"], s["min"], s["max"], s["n"]) == (2.0, 1.0, 3.0, 3)
    assert bench.summarize([])["median"] is None


def test_skip_rules():
    assert bench._skip_reason("zsweep", "lox", 512, False)
    assert bench._skip_reason("bunyk", "post", 1024, False)
    assert bench._skip_reason("bunyk", "post", 512, False) is None
    assert bench._skip_reason("raycast", "lox", 1024, False) is None
    assert bench._skip_reason("zsweep", "lox", 1024, True) is None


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
                         "--mappers", "raycast,cellproj,vtk-pt,zsweep"], timeout=300)
    assert result.returncode == 0, (result.stdout, result.stderr[-3000:])
    with open(out / "interleaved.json") as f:
        results = json.load(f)
    scenes = [(s["dataset"], s["size"], s["camera"]) for s in results["scenes"]]
    assert scenes == [("post", 64, c) for c in bench.CAMERAS]
    for s in results["scenes"]:
        # The CPU mappers are left out (seconds per frame each).
        assert list(s["mappers"]) == ["raycast", "cellproj", "vtk-pt"]
        for m in s["mappers"].values():
            assert len(m["frame_ms"]) == 2 and all(t > 0 for t in m["frame_ms"])
            assert m["median_ms"] > 0 and m["first_ms"] > 0
    text = (out / "INTERLEAVED.md").read_text()
    assert "| raycast |" in text and "x VTK PT" in text
