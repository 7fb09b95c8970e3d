"""``python -m tetvolume.bench.bigmesh`` on tiny grids: every row is complete
(exact tet counts, one mesh build, a peak above the grid) and the tables and
the log-log plot are written.  Timings are never asserted."""

import json
import math
import subprocess
import sys

from conftest import needs_display

from tetvolume.bench import bigmesh


def test_slope_of_a_power_law():
    xs = [1e5, 1e6, 1e7]
    assert math.isclose(bigmesh._slope(xs, [3.0 * x ** 0.75 for x in xs]), 0.75)
    assert math.isclose(bigmesh._slope(xs, [2.0] * 3), 0.0, abs_tol=1e-12)


@needs_display
def test_rows_tables_and_plot(tmp_path):
    out = tmp_path / "bigmesh"
    cmd = [sys.executable, "-m", "tetvolume.bench.bigmesh", "--grids", "3,5", "--frames", "1",
           "--size", "64", "--no-timeseries", "--out", str(out)]
    result = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, (result.stdout, result.stderr[-3000:])
    with open(out / "bigmesh.json") as f:
        rows = json.load(f)["bigmesh"]
    assert [r["tets"] for r in rows] == [5 * 3 ** 3, 5 * 5 ** 3]
    assert [r["points"] for r in rows] == [4 ** 3, 6 ** 3]
    for r in rows:
        assert r["builds"] == 1 and r["error"] == ""
        assert r["peak"] > r["grid_bytes"] > 0
        assert len(r["stage_ms"]) == len(bigmesh.STAGES) and len(r["frame_ms"]) == 1
    text = (out / "BIGMESH.md").read_text()
    assert "| 5^3 | 625 |" in text and "Slopes against the tet count" in text
    assert (out / "bigmesh.png").stat().st_size > 0
