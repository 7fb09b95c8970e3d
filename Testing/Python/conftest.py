"""Shared fixtures for the TetVolume Python tests.

Environment (ctest sets all four; the defaults suit a run from the source tree):

- ``TETVOLUME_DATA_DIR``: the real datasets (default ``<repo>/Data``)
- ``TETVOLUME_BASELINE_DIR``: baseline images (default ``<repo>/Testing/Data/Baseline``)
- ``TETVOLUME_TEMP_DIR``: where failing tests leave their images (default: a
  pytest temporary folder)
- ``PYTHONPATH``: the build tree's ``python`` folder (the venv's .pth file
  points there too)

Rendering needs an X display (``xvfb-run``) or, without ``DISPLAY``,
TetVolume's headless window (EGL or OSMesa, vtkTetHeadlessRenderWindow).
When neither works the rendering tests are skipped, saying why; with
``TETVOLUME_TEST_REQUIRE_OPENGL=1`` (ctest's run without a display) that is
an error instead.
"""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]


def _env_path(name, default):
    value = os.environ.get(name)
    return Path(value) if value else default


DATA_DIR = _env_path("TETVOLUME_DATA_DIR", REPO / "Data")
BASELINE_DIR = _env_path("TETVOLUME_BASELINE_DIR", REPO / "Testing" / "Data" / "Baseline")

HAS_DISPLAY = bool(os.environ.get("DISPLAY")) or sys.platform != "linux"


def headless_problem():
    """'' when TetVolume's headless window makes an OpenGL context here, else why not."""
    import tetvolume

    window = tetvolume.vtkTetHeadlessRenderWindow()
    window.AddObserver("ErrorEvent", lambda *_: None)  # reported by the caller
    problem = "" if window.InitializeContext() else window.GetPlatformError()
    window.Finalize()
    return problem


_NO_OPENGL = "" if HAS_DISPLAY else headless_problem()
if _NO_OPENGL and os.environ.get("TETVOLUME_TEST_REQUIRE_OPENGL") == "1":
    raise pytest.UsageError(f"TETVOLUME_TEST_REQUIRE_OPENGL=1, but {_NO_OPENGL}")
# Rendering tests: an X display or the headless window.
needs_display = pytest.mark.skipif(
    bool(_NO_OPENGL), reason=f"no X display and {_NO_OPENGL}: run the tests under xvfb-run")
needs_opengl = needs_display


@pytest.fixture(scope="session")
def data_dir():
    if not DATA_DIR.is_dir():
        pytest.fail(f"the data folder {DATA_DIR} does not exist (set TETVOLUME_DATA_DIR)")
    return DATA_DIR


@pytest.fixture(scope="session")
def baseline_dir():
    return BASELINE_DIR


@pytest.fixture(scope="session")
def temp_dir(tmp_path_factory):
    value = os.environ.get("TETVOLUME_TEMP_DIR")
    path = Path(value) if value else tmp_path_factory.mktemp("tetvolume")
    path.mkdir(parents=True, exist_ok=True)
    return path


@pytest.fixture(scope="session", autouse=True)
def _pyvista_offscreen():
    import pyvista

    pyvista.OFF_SCREEN = True
    yield


@pytest.fixture(scope="session")
def check_baseline(baseline_dir, temp_dir):
    """check_baseline(image, "python_name.png", min_psnr=40.0): compare with a baseline.

    image: an (h, w, 3) uint8 array or a path.  On failure, or when the
    baseline is missing, the new image goes to TETVOLUME_TEMP_DIR and the test
    FAILS saying where it is (a missing baseline never passes).
    """
    from tetvolume.images import compare, difference_image, write_image

    def check(image, name, min_psnr=40.0):
        baseline = baseline_dir / name
        stem = Path(name).stem
        new = temp_dir / f"{stem}-new.png"
        if isinstance(image, (str, Path)):
            image = _read_rgb(image)
        image = np.ascontiguousarray(image)
        if not baseline.exists():
            write_image(new, image)
            pytest.fail(f"baseline {baseline} is missing: the new image is {new}; look at it, "
                        f"and if it is right copy it to {baseline}")
        try:
            result = compare(image, baseline)
        except Exception as e:  # e.g. a baseline of another size
            write_image(new, image)
            pytest.fail(f"{name}: cannot compare with the baseline ({e}); new image {new}")
        if result.psnr < min_psnr:
            write_image(new, image)
            diff = temp_dir / f"{stem}-diff.png"
            write_image(diff, difference_image(new, baseline, scale=4.0))
            pytest.fail(f"{name}: {result} is below {min_psnr} dB; new image {new}, "
                        f"difference (x4) {diff}")
        return result

    return check


def _read_rgb(path):
    from tetvolume.images import read_image

    img = read_image(path)
    return (np.clip(img[..., :3], 0, 1) * 255 + 0.5).astype(np.uint8)


def environment(**changes):
    """This process's environment with changes (a value of None unsets the variable)."""
    env = os.environ.copy()
    for key, value in changes.items():
        if value is None:
            env.pop(key, None)
        else:
            env[key] = str(value)
    return env


@pytest.fixture(scope="session")
def run_cli():
    """run_cli(*args, timeout=..., env={...}) -> CompletedProcess of ``python -m tetvolume args``.

    env: variables to set on top of this process's, None to unset one.
    """

    def run(*args, timeout=300, cwd=None, env=None):
        cmd = [sys.executable, "-m", "tetvolume", *[str(a) for a in args]]
        return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, cwd=cwd,
                              env=environment(**(env or {})))

    return run


@pytest.fixture
def spx_path(data_dir):
    return data_dir / "spx" / "spx.vtk"


@pytest.fixture
def post_path(data_dir):
    return data_dir / "small" / "post.vtk"


def pytest_report_header(config):
    import tetvolume

    return (f"tetvolume {tetvolume.__version__} from {Path(tetvolume.__file__).parent}; "
            f"data {DATA_DIR}; baselines {BASELINE_DIR}")
