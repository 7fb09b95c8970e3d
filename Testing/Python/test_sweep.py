"""The random camera sweep (``tetvolume sweep``): its quick subset, and the command line.

The quick subset is the sweep's scenes 0..QUICK_COUNT-1 of QUICK_SEED on the
four small meshes (every camera kind), each mapper held to the issues'
bounds against the exact reference, and the cell projection to 4/255 (issue
17's target).  The full sweep over all six meshes runs in ``make bench``.
"""

import re

import numpy as np
import pytest
from conftest import needs_display

QUICK_SEED = 1
QUICK_COUNT = 48
PROJECTION_MAX_ERROR = 4.0  # /255
# The quick subset's scenes that one mapper fails, each a README known
# limit (scene: (mapper, why)); the other mapper is held to its bounds there.
KNOWN = {
    2: ("raycast", "the eye 1.4e-6 above post.vtk's flat top, one ray running just under it "
                   "for 2.5 units: the ray caster leaves it empty"),
}


@pytest.fixture(scope="module")
def loader(data_dir):
    from tetvolume import sweep

    loaded = {}

    def load(name):
        if name not in loaded:
            loaded[name] = sweep.Mesh(name, str(data_dir))
        return loaded[name]

    return load


def test_scenes_are_reproducible_from_seed_and_index(loader):
    from tetvolume import sweep

    first = sweep.make_scene(5, 17, loader)
    again = sweep.make_scene(5, 17, loader)
    assert first.describe() == again.describe()
    assert first.kind == sweep.KINDS[17 % len(sweep.KINDS)]
    assert sweep.make_scene(5, 18, loader).describe() != first.describe()
    # A subset keeps each scene's own camera.
    subset = sweep.select_scenes(5, 24, ("tetra",), sweep.KINDS, loader)
    for scene in subset:
        assert scene.describe() == sweep.make_scene(5, scene.index, loader).describe()


def test_cameras_of_every_kind_sit_where_they_say(loader):
    from tetvolume import sweep

    for index in range(36):
        scene = sweep.make_scene(2, index, loader)
        mesh = loader(scene.mesh)
        eye = np.array(scene.position)
        if scene.kind == "vertex":
            assert np.min(np.linalg.norm(mesh.points - eye, axis=1)) == 0.0
        elif scene.kind == "axis":
            d = np.array(scene.position) - np.array(scene.focal)
            assert np.count_nonzero(d) == 1
        elif scene.kind == "random":
            reach = np.linalg.norm(eye - np.array(scene.focal)) / mesh.radius
            assert 1.3 <= reach <= 4.0


@needs_display
def test_quick_sweep_within_bounds(loader):
    from tetvolume import sweep

    scenes = sweep.select_scenes(QUICK_SEED, QUICK_COUNT, sweep.SMALL_MESHES, sweep.KINDS, loader)
    assert {s.kind for s in scenes} == set(sweep.KINDS)
    results = sweep.run(scenes, loader)
    assert len(results) == 2 * len(scenes)
    bad = [r for r in results if (r["fails"] or
           (r["method"] == "projection" and r["max"] > PROJECTION_MAX_ERROR)) and
           KNOWN.get(r["scene"].index, ("",))[0] != r["method"]]
    report = "\n".join(sweep.summary(results)) + "\n" + "\n".join(
        f"scene {r['scene'].index} {r['method']}: {r['psnr']:.1f} dB, {r['max']:.0f}/255; "
        f"{r['scene'].describe()}; {r['scene'].command()}" for r in bad)
    assert not bad, report


@needs_display
def test_cli_renders_one_scene_again(run_cli, data_dir, tmp_path):
    # Scene 5 of seed 1 is on the toy mesh: quick.
    from tetvolume import sweep

    scene = sweep.make_scene(1, 5, lambda name: sweep.Mesh(name, str(data_dir)))
    result = run_cli("sweep", "--data", data_dir, "--seed", 1, "--scene", 5, "--save", tmp_path)
    assert result.returncode == 0, (result.stdout, result.stderr)
    assert "tetvolume sweep --seed 1 --scene 5" in result.stdout
    assert scene.describe() in result.stdout
    assert re.search(r"^\| \*\*all\*\* \| 1 \|", result.stdout, re.M)
    names = sorted(p.name for p in tmp_path.iterdir())
    assert "seed1-scene5-reference.png" in names and "seed1-scene5-projection-diff.png" in names


def test_cli_bad_mesh_name_is_one_line(run_cli, data_dir):
    result = run_cli("sweep", "--data", data_dir, "--meshes", "nosuchmesh")
    assert result.returncode == 1
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "nosuchmesh" in lines[0] and "Traceback" not in result.stderr


# Scenes of seed 1 whose rays lie within float rounding of a plane of faces
# across which the scalar jumps (23: LOX post and 269: post.vtk along an axis
# through a vertex, cell scalars; 197: Blunt Fin along z in its boundary
# plane y = 0, maximum intensity).  Against the exact pixel rays the mappers
# were 89, 23 and 125/255 off there; the reference casts their float rays
# (MatchMapperRounding) and breaks exact ties as their walk does.
TIES = (23, 197, 269)
# Eyes exactly on a seam of duplicated points (99: post.vtk, 123: LOX post),
# where the ray caster left parts of the picture dark (67 and 33/255): its
# rays that the start walk loses through the seam start from its other side.
SEAMS = (99, 123)


@needs_display
@pytest.mark.parametrize("index", TIES + SEAMS)
def test_former_limits_within_1_of_255(loader, index):
    from tetvolume import sweep

    scene = sweep.make_scene(1, index, loader)
    results = sweep.run([scene], loader)
    for r in results:
        assert r["max"] <= 1.0, (f"{r['method']}: {r['psnr']:.1f} dB, {r['max']:.0f}/255; "
                                 f"{scene.describe()}; {scene.command()}")
