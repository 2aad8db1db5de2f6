"""mmm.selftest(): the built-in scenes against the table this build carries, as `mmm selftest`."""
import json
import subprocess

import pytest

import mmm


def test_selftest_passes_on_this_build_for_its_pixel_contract():
    result = mmm.selftest()
    failed = [s for s in result["scenes"] if not s["passed"]]
    assert failed == [] and result["stale"] == []
    assert result["passed"] is True and result["failures"] == 0
    assert result["pixel_contract"] == result["table_contract"] == mmm.PIXEL_CONTRACT_VERSION
    names = [s["name"] for s in result["scenes"]]
    assert len(names) == len(set(names))
    assert {"demo_t040", "filter_trilinear", "light_spot", "fill_rule", "blend_shapes"} <= set(names)
    for scene in result["scenes"]:
        assert scene["expected"] == scene["actual"]
        assert scene["actual"].startswith("0x") and len(scene["actual"]) == 18
        assert scene["covers"]


def test_selftest_is_what_the_command_line_prints_as_json(mmm_exe):
    run = subprocess.run([mmm_exe, "selftest", "--json", "--threads", "3"], capture_output=True, text=True, check=False)
    assert run.returncode == 0, run.stdout + run.stderr
    assert json.loads(run.stdout) == mmm.selftest(threads=3)


def test_selftest_threads_must_be_a_whole_number_of_at_least_zero():
    with pytest.raises(TypeError, match="threads must be an integer"):
        mmm.selftest(threads=1.5)
    with pytest.raises(ValueError, match="threads must be >= 0"):
        mmm.selftest(threads=-1)
