"""`mmm golden check --shard K/N` run as N separate processes, then `mmm golden merge`: the
merged counts are exact, the merged JUnit file is the unsharded run's byte for byte (both list
the scenes sorted by name and carry no times), an empty shard warns, and inconsistent inputs
are FILE:LINE:COL errors that leave no output.

Usage: shard_merge_test.py MMM WORK_DIR"""
import json
import os
import re
import shutil
import subprocess
import sys

MMM, WORK = sys.argv[1], sys.argv[2]
ENV = {k: v for k, v in os.environ.items() if k != "CI"}
OBJ = "v -0.8 -0.7 0 1 0 0\nv 0.9 -0.5 0 0 1 0\nv -0.1 0.85 0 0 0 1\nf 1 2 3\n"
SCENES = ["alpha", "bravo", "charlie", "delta", "echo"]  # bravo fails, delta is skipped


def mmm(*args):
    return subprocess.run([MMM, *args], env=ENV, capture_output=True, text=True)


def scene_json(eye):
    return json.dumps({"mesh_a": "tri.obj", "size": [24, 24], "lighting": False,
                       "camera": {"eye": [0, 0, eye], "target": [0, 0, 0]}})


def make_suite(root):
    for name in SCENES:
        os.makedirs(os.path.join(root, name))
        with open(os.path.join(root, name, "tri.obj"), "w") as f:
            f.write(OBJ)
        with open(os.path.join(root, name, "scene.json"), "w") as f:
            f.write(scene_json(2.5))
    assert mmm("golden", "update", "--all", "--golden-dir", root).returncode == 0
    with open(os.path.join(root, "bravo", "scene.json"), "w") as f:
        f.write(scene_json(2.7))  # the render no longer matches its reference
    with open(os.path.join(root, "tolerances.json"), "w") as f:
        json.dump({"images": {"delta/expected.png": {"skip": "known to differ", "why": "test"},
                              "echo/expected.png": {"fail": 0.004, "why": "dithered in the other engine"}}}, f)


def check(root, out, shard=None):
    args = ["golden", "check", "--golden-dir", root, "--report-dir", out, "--junit", os.path.join(out, "junit.xml")]
    return mmm(*args, *(["--shard", shard] if shard else []))


def main():
    shutil.rmtree(WORK, ignore_errors=True)
    suite = os.path.join(WORK, "golden")
    make_suite(suite)

    whole = check(suite, os.path.join(WORK, "whole"))
    assert whole.returncode == 1, whole.stdout + whole.stderr
    shards = []
    for k in (1, 2, 3):
        out = os.path.join(WORK, "shard%d" % k)
        r = check(suite, out, "%d/3" % k)
        assert r.returncode in (0, 1), r.stdout + r.stderr
        shards.append(out)
    merged = os.path.join(WORK, "merged")
    r = mmm("golden", "merge", *shards, "-o", merged)
    assert r.returncode == 1, r.stdout + r.stderr  # bravo failed
    assert "golden: merged 3 results folders: 1 of 5 failed, 5 comparisons" in r.stdout, r.stdout

    with open(os.path.join(merged, "junit.xml")) as f:
        merged_junit = f.read()
    with open(os.path.join(WORK, "whole", "junit.xml")) as f:
        whole_junit = f.read()
    assert merged_junit == whole_junit, merged_junit + "\n---\n" + whole_junit
    assert 'tests="5" failures="1" errors="0" skipped="1"' in merged_junit, merged_junit

    with open(os.path.join(merged, "summary.json")) as f:
        summary = json.load(f)
    statuses = sorted((c["name"], c["status"]) for c in summary["comparisons"])
    assert statuses == [("alpha", "passed"), ("bravo", "failed"), ("charlie", "passed"), ("delta", "skipped"),
                        ("echo", "passed")], statuses
    with open(os.path.join(merged, "index.html")) as f:
        html = f.read()
    assert "<h1>mmm golden merge: 1 of 5 scenes failed</h1>" in html, html[:400]
    assert 'id="count-passed">3<' in html and 'id="count-skipped">1<' in html
    assert "mmm golden update --golden-dir %s bravo" % suite in html
    for image in summary["written"]:
        assert os.path.isfile(os.path.join(merged, image)), image

    # An empty shard: with 5 scenes and 9 shards some hold none; check and merge both warn.
    empty = [k for k in range(1, 10) if not mmm("golden", "list", "--golden-dir", suite, "--shard", "%d/9" % k).stdout]
    assert empty, "expected an empty shard of 9"
    out = os.path.join(WORK, "empty")
    r = check(suite, out, "%d/9" % empty[0])
    assert r.returncode == 0 and "has none of the 5 scenes: it checks nothing" in r.stderr and "[shard-empty]" in r.stderr, r.stderr
    assert 'tests="0"' in open(os.path.join(out, "junit.xml")).read()
    r = mmm("golden", "merge", *shards, out, "-o", os.path.join(WORK, "merged_empty"))
    assert r.returncode == 1 and re.search(r"empty: warning: no comparison in it .*\[shard-empty\]", r.stderr), r.stderr

    # Inconsistent inputs: exit 2, a located error, and no output folder.
    def refused(args, pattern):
        target = os.path.join(WORK, "refused")
        r = mmm("golden", "merge", *args, "-o", target)
        assert r.returncode == 2, (args, r.returncode, r.stdout, r.stderr)
        assert re.search(pattern, r.stderr), (pattern, r.stderr)
        assert not os.path.exists(target), "partial output left"

    refused([shards[0], shards[0]], r"shard1: error: given twice.*\[results-conflict\]")
    twin = os.path.join(WORK, "twin")
    shutil.copytree(os.path.join(WORK, "whole"), twin)
    refused([*shards, twin], r"twin/summary\.json:\d+:\d+: error: \w+/expected\.png is also in .*\[results-conflict\]")
    broken = os.path.join(WORK, "broken")
    shutil.copytree(shards[0], broken)
    with open(os.path.join(broken, "summary.json"), "w") as f:
        f.write('{"written_by": "mmm golden check",\n  "comparisons": [}\n')
    refused([broken], r"broken/summary\.json:2:\d+: error: invalid JSON: .*\[invalid-results\]")
    shutil.copy(os.path.join(shards[0], "summary.json"), os.path.join(broken, "summary.json"))
    with open(os.path.join(broken, "junit.xml"), "w") as f:
        f.write('<?xml version="1.0"?>\n<testsuite name="x">\n  <testcase name="a">\n</testsuite>\n')
    refused([broken], r"broken/junit\.xml:\d+:\d+: error: invalid XML: .*\[invalid-results\]")
    os.unlink(os.path.join(broken, "junit.xml"))
    refused([broken], r"broken: error: no JUnit file \(\*\.xml\) in it.*\[file-unreadable\]")
    os.unlink(os.path.join(broken, "summary.json"))
    refused([broken], r"broken/summary\.json: error: not found.*\[file-unreadable\]")
    print("shard_merge: 3 shards merged, 5 scenes (1 failed, 1 skipped), JUnit equal to the unsharded run's; "
          "6 inconsistent inputs refused")


main()
