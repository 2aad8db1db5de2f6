"""mmm.trace(): the dict of `mmm trace --json`, whose rgba8 is the pixel mmm.render() gives."""
import json
import subprocess

import pytest

import mmm


def test_trace_gives_the_rendered_pixels(repo):
    scene = repo / "golden/spot_dissolve_half/scene.json"
    image = mmm.render(scene, size=(64, 48))
    for x, y in [(0, 0), (32, 24), (20, 30), (63, 47), (40, 10), (25, 25)]:
        traced = mmm.trace(scene, x, y, size=(64, 48))
        assert traced["pixel"] == [x, y] and traced["size"] == [64, 48]
        assert traced["rgba8"] == image[y, x].tolist(), (x, y)
        assert (traced["winner"] is None) == (traced["candidates"] == [] or
                                               not any(c["passed"] for c in traced["candidates"]))


def test_trace_is_the_json_of_the_command(repo, mmm_exe):
    scene = repo / "golden/cube_t050/scene.json"
    run = subprocess.run([mmm_exe, "trace", "--scene", str(scene), "--pixel", "128,128", "--json"],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    traced = mmm.trace(scene, 128, 128)
    assert traced == json.loads(run.stdout)
    # Where the visible triangle was written: its f line in both files of the morph.
    assert [(p["line"], p["what"]) for p in traced["triangle_sources"]] == [(80, "f"), (80, "f")]
    assert [p["what"] for p in traced["input_corners"][0]["sources"][:3]] == ["v 17", "vt 17", "vn 17"]


def test_trace_outside_the_image_is_a_value_error(repo):
    scene = repo / "golden/cube_t050/scene.json"
    with pytest.raises(ValueError, match=r"trace\(\): pixel 256,3 is outside the 256x256 image"):
        mmm.trace(scene, 256, 3)
    with pytest.raises(TypeError, match=r"trace\(\): x must be an integer"):
        mmm.trace(scene, 1.5, 3)
    with pytest.raises(TypeError, match=r"trace\(\) got unknown keyword arguments: float"):
        mmm.trace(scene, 1, 3, float=True)
