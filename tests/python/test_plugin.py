"""The pytest plugin, run in scratch pytest sessions (pytester): pass, fail and its report,
--mmm-generate and its refusal under CI, the hash library, default names, ini options, the
summary, the results housekeeping and pytest-xdist."""
import json
import os

import numpy
import pytest

import mmm

TEST_FILE = """
import numpy

def image(changed=False):
    pixels = numpy.zeros((8, 8, 4), numpy.uint8)
    pixels[..., 3] = 255
    pixels[2:6, 2:6, 0] = 200
    if changed:
        pixels[3, 4, 1] = 1
    return pixels

def test_same(mmm_image):
    mmm_image.check("square", image())

def test_changed(mmm_image):
    mmm_image.check("square", image(changed=True))

def test_changed_within_tolerance(mmm_image):
    mmm_image.check("square", image(changed=True), fail=1 / 255)
"""


@pytest.fixture(autouse=True)
def importable_mmm(monkeypatch):
    """The scratch sessions run in another folder: they find mmm where the outer pytest run did."""
    package_parent = os.path.dirname(os.path.dirname(os.path.abspath(mmm.__file__)))
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join([package_parent, os.environ.get("PYTHONPATH", "")]))


@pytest.fixture
def suite(pytester, monkeypatch):
    monkeypatch.delenv("CI", raising=False)
    pytester.makepyfile(test_images=TEST_FILE)
    return pytester


def run(suite, *args):
    return suite.runpytest_subprocess("-p", "mmm.pytest_plugin", "-p", "no:cacheprovider", *args)


def reference(pixels_changed=False):
    pixels = numpy.zeros((8, 8, 4), numpy.uint8)
    pixels[..., 3] = 255
    pixels[2:6, 2:6, 0] = 200
    if pixels_changed:
        pixels[3, 4, 1] = 1
    return pixels


def test_generate_then_compare(suite):
    generated = run(suite, "--mmm-generate", "-k", "test_same")
    generated.assert_outcomes(passed=1, deselected=2)
    made = suite.path / "mmm-baseline" / "square.png"
    assert numpy.array_equal(mmm.read_image(made), reference())

    result = run(suite)
    result.assert_outcomes(passed=2, failed=1)
    result.stdout.fnmatch_lines(["_* test_changed _*",
                                 "mmm: square: 1 pixels differ (1.56%), max 0.00392157 (1/255) at (4, 3, G)",
                                 "  report: %s" % (suite.path / "mmm-results" / "report.html")])
    report = suite.path / "mmm-results" / "report.html"
    assert report.is_file()
    html = report.read_text()
    assert "square/diff.png" in html and "test_images.py::test_changed" in html
    folder = suite.path / "mmm-results" / "square"
    assert numpy.array_equal(mmm.read_image(folder / "actual.png"), reference(pixels_changed=True))
    assert numpy.array_equal(mmm.read_image(folder / "expected.png"), reference())
    assert mmm.read_image(folder / "diff.png").shape[1] == 8  # the legend strip adds rows only


def test_a_passing_run_writes_no_report(suite):
    run(suite, "--mmm-generate", "-k", "test_same").assert_outcomes(passed=1, deselected=2)
    run(suite, "-k", "test_same or tolerance").assert_outcomes(passed=2, deselected=1)
    assert not (suite.path / "mmm-results").exists()


def test_a_missing_reference_fails_and_says_how_to_make_it(suite):
    result = run(suite, "-k", "test_same")
    result.assert_outcomes(failed=1, deselected=2)
    result.stdout.fnmatch_lines(["*no reference *square.png; make it with pytest --mmm-generate*"])


def test_options_choose_the_folders(suite):
    run(suite, "--mmm-generate", "--mmm-baseline-dir", "refs", "-k", "test_same").assert_outcomes(
        passed=1, deselected=2)
    assert (suite.path / "refs" / "square.png").is_file()
    run(suite, "--mmm-baseline-dir", "refs", "--mmm-results-dir", "out").assert_outcomes(passed=2, failed=1)
    assert (suite.path / "out" / "report.html").is_file()


@pytest.mark.parametrize("ci", ["true", "1", "yes"])
def test_generate_is_refused_under_ci(suite, monkeypatch, ci):
    monkeypatch.setenv("CI", ci)
    result = run(suite, "--mmm-generate")
    assert result.ret == pytest.ExitCode.USAGE_ERROR
    result.stderr.fnmatch_lines(["*--mmm-generate: refused under CI (CI=%s)*" % ci])
    assert not (suite.path / "mmm-baseline").exists()


@pytest.mark.parametrize("ci", ["false", "0", ""])
def test_generate_runs_when_ci_says_no(suite, monkeypatch, ci):
    monkeypatch.setenv("CI", ci)
    run(suite, "--mmm-generate", "-k", "test_same").assert_outcomes(passed=1, deselected=2)


def test_hash_library_passes_and_fails(suite):
    library = suite.path / "hashes.json"
    library.write_text(json.dumps({"square": mmm.pixel_hash(reference())}))
    result = run(suite, "--mmm-hash-library", str(library))
    # No reference image is needed: the hash decides. The tolerance does not help a hash.
    result.assert_outcomes(passed=1, failed=2)
    result.stdout.fnmatch_lines(["_* test_changed _*", "mmm: square: pixel hash %s, the library has %s"
                                 % (mmm.pixel_hash(reference(True)), mmm.pixel_hash(reference()))])


def test_hash_mismatch_gets_the_image_report(suite):
    run(suite, "--mmm-generate", "-k", "test_same").assert_outcomes(passed=1, deselected=2)
    library = suite.path / "hashes.json"
    library.write_text(json.dumps({"square": mmm.pixel_hash(reference())}))
    result = run(suite, "--mmm-hash-library", str(library), "-k", "test_changed and not tolerance")
    result.assert_outcomes(failed=1, deselected=2)
    result.stdout.fnmatch_lines(["*pixel hash *; against *square.png: 1 pixels differ*"])
    assert "square/diff.png" in (suite.path / "mmm-results" / "report.html").read_text()


def test_a_name_missing_from_the_hash_library_fails(suite):
    library = suite.path / "hashes.json"
    library.write_text("{}")
    result = run(suite, "--mmm-hash-library", str(library), "-k", "test_same")
    result.assert_outcomes(failed=1, deselected=2)
    result.stdout.fnmatch_lines(["*no hash for 'square' in *hashes.json*"])


def test_generate_hash_library(suite):
    out = suite.path / "made.json"
    run(suite, "--mmm-generate", "--mmm-generate-hash-library", str(out), "-k", "test_same").assert_outcomes(
        passed=1, deselected=2)
    assert json.loads(out.read_text()) == {"square": mmm.pixel_hash(reference())}
    assert [p.name for p in suite.path.iterdir() if p.name.startswith(".mmm-")] == []


def test_a_malformed_hash_library_is_a_usage_error(suite):
    library = suite.path / "hashes.json"
    library.write_text('{"square": "abc"}')
    result = run(suite, "--mmm-hash-library", str(library))
    assert result.ret == pytest.ExitCode.USAGE_ERROR
    result.stderr.fnmatch_lines(["*--mmm-hash-library: *hashes.json: expected a JSON object of name: SHA-256*"])


def test_bad_names_are_refused(pytester):
    pytester.makepyfile(test_names="""
import numpy, pytest
def test_name(mmm_image):
    with pytest.raises(ValueError):
        mmm_image.check("../escape", numpy.zeros((1, 1, 4), numpy.uint8))
""")
    result = run(pytester)
    result.assert_outcomes(passed=1)
    assert not [line for line in result.outlines if line.startswith("mmm:")]  # nothing was checked


def test_a_reference_of_another_size_fails_with_both_sizes(suite):
    run(suite, "--mmm-generate", "-k", "test_same").assert_outcomes(passed=1, deselected=2)
    mmm.write_image(suite.path / "mmm-baseline" / "square.png", numpy.zeros((4, 6, 4), numpy.uint8))
    result = run(suite, "-k", "test_same")
    result.assert_outcomes(failed=1, deselected=2)
    result.stdout.fnmatch_lines(["mmm: square: expected is 6x4, actual is 8x8"])
    html = (suite.path / "mmm-results" / "report.html").read_text()
    assert "square/expected.png" in html and "square/diff.png" not in html


# --- names, counts, summaries, ini options, results housekeeping, pytest-xdist ---------------

MANY_FILE = """
import os, numpy, pytest

def image(value):
    pixels = numpy.zeros((4, 4, 4), numpy.uint8)
    pixels[..., 3] = 255
    pixels[1, 1, 0] = value
    return pixels

@pytest.mark.parametrize("value", [10, 20, 30, 40])
def test_many(mmm_image, value):
    with open("worker-%d" % value, "w") as f:  # which xdist worker ran the test
        f.write(os.environ.get("PYTEST_XDIST_WORKER", "none"))
    mmm_image.check("many_%d" % value, image(value))
"""


def many_reference(value):
    pixels = numpy.zeros((4, 4, 4), numpy.uint8)
    pixels[..., 3] = 255
    pixels[1, 1, 0] = value
    return pixels


def summary(path):
    return json.loads((path / "mmm-results" / "summary.json").read_text())


def test_diff_result_crosses_processes():
    import pickle
    result = mmm.diff(reference(), reference(pixels_changed=True))
    copy = pickle.loads(pickle.dumps(result))
    assert copy.to_json() == result.to_json() and copy.max_values == result.max_values
    assert (copy.verdict, copy.over_fail, copy.max_at) == ("fail", 1, (4, 3, 1))


def test_the_report_counts_every_comparison_of_the_session(suite):
    run(suite, "--mmm-generate", "-k", "test_same").assert_outcomes(passed=1, deselected=2)
    result = run(suite)  # test_changed fails first, then test_changed_within_tolerance passes
    result.assert_outcomes(passed=2, failed=1)
    result.stdout.fnmatch_lines(["mmm: 3 compared, 1 failed (report: %s)" % (suite.path / "mmm-results" / "report.html")])
    assert "pytest (mmm.pytest_plugin): 1 of 3 comparisons failed" in (suite.path / "mmm-results" / "report.html").read_text()
    comparisons = summary(suite.path)["comparisons"]
    assert [(c["test"].split("::")[1], c["status"]) for c in comparisons] == [
        ("test_same", "passed"), ("test_changed", "failed"), ("test_changed_within_tolerance", "passed")]
    assert summary(suite.path)["written_by"] == "mmm.pytest_plugin"
    assert "Infinity" not in (suite.path / "mmm-results" / "summary.json").read_text()  # strict JSON
    failed = comparisons[1]
    assert failed["numbers"]["over_fail"] == 1 and failed["numbers"]["result"] == "fail"
    assert failed["images"] == {"actual": "square/actual.png", "expected": "square/expected.png",
                                "diff": "square/diff.png"}
    assert failed["hash"] == mmm.pixel_hash(reference(pixels_changed=True))


def test_the_report_says_what_made_it_the_tolerance_its_why_and_how_to_accept(pytester, monkeypatch):
    monkeypatch.delenv("CI", raising=False)
    pytester.makepyfile(test_why="""
import numpy

def image(value):
    pixels = numpy.zeros((20, 20, 4), numpy.uint8)
    pixels[..., 3] = 255
    pixels[17, 3, 1] = value
    return pixels

def test_dot(mmm_image):
    mmm_image.check("dot", image(VALUE), fail=0.002, why="dithered sky in the other engine")
""".replace("VALUE", "0"))
    run(pytester, "--mmm-generate").assert_outcomes(passed=1)
    (pytester.path / "test_why.py").write_text((pytester.path / "test_why.py").read_text().replace("image(0)", "image(9)"))
    run(pytester).assert_outcomes(failed=1)
    html = (pytester.path / "mmm-results" / "report.html").read_text()
    assert "<h1>pytest (mmm.pytest_plugin): 1 of 1 comparisons failed</h1>" in html
    assert "<code>fail 0.002</code> &mdash; why: <span class=\"why\">dithered sky in the other engine</span>" in html
    assert "<code class=\"accept-command\">pytest --mmm-generate &#39;test_why.py::test_dot&#39;</code>" in html
    assert html.index("id=\"count-failed\">1<") < html.index("<h2 class=\"index\">") < html.index("dot/actual.png")
    assert "expected, &times;12 around (3, 17)" in html and "class=\"zoom\" src=\"dot/actual.png\"" in html
    comparison = summary(pytester.path)["comparisons"][0]
    assert (comparison["tolerance"], comparison["why"], comparison["accept"]) == (
        "fail 0.002", "dithered sky in the other engine", "pytest --mmm-generate 'test_why.py::test_dot'")


def test_a_passing_run_removes_the_previous_results_but_not_a_users_files(suite):
    run(suite, "--mmm-generate", "-k", "test_same").assert_outcomes(passed=1, deselected=2)
    run(suite).assert_outcomes(passed=2, failed=1)
    results = suite.path / "mmm-results"
    assert (results / "report.html").is_file() and (results / "square" / "diff.png").is_file()
    (results / "notes.txt").write_text("mine")
    (results / "square" / "mine.png").write_bytes(b"mine")
    run(suite, "-k", "test_same").assert_outcomes(passed=1, deselected=2)
    assert sorted(str(p.relative_to(results)) for p in results.rglob("*")) == [
        "notes.txt", "square", "square/mine.png"]


def test_a_summary_json_the_plugin_did_not_write_keeps_the_folder_untouched(suite):
    results = suite.path / "mmm-results"
    results.mkdir()
    (results / "report.html").write_text("mine")
    (results / "summary.json").write_text(json.dumps({"written": ["report.html", "mine.txt"]}))
    (results / "mine.txt").write_text("mine")
    run(suite, "--mmm-generate", "-k", "test_same").assert_outcomes(passed=1, deselected=2)
    assert sorted(p.name for p in results.iterdir()) == ["mine.txt", "report.html", "summary.json"]


def test_the_report_and_hash_library_respect_the_umask(suite):
    run(suite, "--mmm-generate", "-k", "test_same").assert_outcomes(passed=1, deselected=2)
    previous = os.umask(0o022)
    try:
        run(suite, "--mmm-generate-hash-library", "made.json").assert_outcomes(passed=2, failed=1)
    finally:
        os.umask(previous)
    for path in (suite.path / "made.json", suite.path / "mmm-results" / "report.html",
                 suite.path / "mmm-results" / "summary.json"):
        assert oct(path.stat().st_mode & 0o777) == oct(0o644), path


def test_generating_says_what_it_wrote(suite):
    first = run(suite, "--mmm-generate", "-k", "test_same")
    first.assert_outcomes(passed=1, deselected=2)
    first.stdout.fnmatch_lines(["mmm: 1 generated, 0 compared"])
    again = run(suite, "--mmm-generate", "-k", "test_same or tolerance")
    again.assert_outcomes(passed=2, deselected=1)
    again.stdout.fnmatch_lines(["mmm: 1 updated, 1 unchanged, 0 compared"])
    assert numpy.array_equal(mmm.read_image(suite.path / "mmm-baseline" / "square.png"), reference(True))


def test_ini_options_and_the_command_line_over_them(suite):
    suite.makeini("[pytest]\nmmm_baseline_dir = refs\nmmm_results_dir = out\nmmm_default_fail = 1/255\n")
    run(suite, "--mmm-generate", "-k", "test_same").assert_outcomes(passed=1, deselected=2)
    assert (suite.path / "refs" / "square.png").is_file()
    run(suite).assert_outcomes(passed=3)  # the default tolerance lets test_changed pass
    mmm.write_image(suite.path / "other.png", reference())
    os.mkdir(suite.path / "other")
    os.rename(suite.path / "other.png", suite.path / "other" / "square.png")
    result = run(suite, "--mmm-baseline-dir", "other", "--mmm-results-dir", "out2", "-k", "test_changed")
    result.assert_outcomes(passed=2, deselected=1)
    (suite.path / "refs" / "square.png").unlink()
    run(suite, "-k", "test_same").assert_outcomes(failed=1, deselected=2)
    assert (suite.path / "out" / "report.html").is_file()


def test_a_bad_default_tolerance_is_a_usage_error(suite):
    suite.makeini("[pytest]\nmmm_default_fail = a lot\n")
    result = run(suite)
    assert result.ret == pytest.ExitCode.USAGE_ERROR
    result.stderr.fnmatch_lines(["*mmm_default_fail: 'a lot' is not a number or a fraction such as 1/255*"])


def test_names_default_to_the_test_id(pytester, monkeypatch):
    monkeypatch.delenv("CI", raising=False)
    pytester.makepyfile(test_named="""
import numpy, pytest
pixels = numpy.zeros((2, 2, 4), numpy.uint8)

def test_plain(mmm_image):
    mmm_image.check(pixels)
    mmm_image.check(pixels)

class TestGroup:
    @pytest.mark.parametrize("size", [1, "a b"])
    def test_sized(self, mmm_image, size):
        mmm_image.check(pixels)
""")
    result = run(pytester, "--mmm-generate")
    result.assert_outcomes(passed=3)
    result.stdout.fnmatch_lines(["mmm: 4 generated, 0 compared"])
    suffix = __import__("hashlib").sha256(b"test_named.py::TestGroup::test_sized[a b]").hexdigest()[:8]
    assert sorted(p.name for p in (pytester.path / "mmm-baseline").iterdir()) == sorted([
        "test_named.test_plain.png", "test_named.test_plain-2.png", "test_named.TestGroup.test_sized.1.png",
        "test_named.TestGroup.test_sized.a_b-%s.png" % suffix])
    run(pytester).assert_outcomes(passed=3)


def test_generating_a_hash_library_needs_no_references(suite):
    out = suite.path / "made.json"
    result = run(suite, "--mmm-generate-hash-library", str(out))
    result.assert_outcomes(passed=3)
    result.stdout.fnmatch_lines(["mmm: 3 hashed, 0 compared", "mmm: hash library %s: 1 images" % out])
    assert json.loads(out.read_text()) == {"square": mmm.pixel_hash(reference(True))}


def test_results_always_writes_passing_comparisons(suite):
    run(suite, "--mmm-generate", "-k", "test_same").assert_outcomes(passed=1, deselected=2)
    run(suite, "--mmm-results-always", "-k", "test_same").assert_outcomes(passed=1, deselected=2)
    results = suite.path / "mmm-results"
    html = (results / "report.html").read_text()
    assert "pytest (mmm.pytest_plugin): 0 of 1 comparisons failed" in html and "square/actual.png" in html
    assert numpy.array_equal(mmm.read_image(results / "square" / "actual.png"), reference())
    assert (results / "square" / "diff.png").is_file()
    [comparison] = summary(suite.path)["comparisons"]
    assert comparison["status"] == "passed" and comparison["numbers"]["over_fail"] == 0


def test_unused_references_are_listed_and_removed(suite):
    run(suite, "--mmm-generate", "-k", "test_same").assert_outcomes(passed=1, deselected=2)
    baseline = suite.path / "mmm-baseline"
    (baseline / "old").mkdir()
    mmm.write_image(baseline / "old" / "gone.png", reference())
    listed = run(suite, "--mmm-unused", "-k", "test_same")
    listed.stdout.fnmatch_lines(["mmm: 1 reference images in %s no check used in this run "
                                 "(meaningful only when every test ran):" % baseline, "  old/gone.png"])
    refused = run(suite, "--mmm-unused=remove", "-k", "test_same")
    refused.stdout.fnmatch_lines(["mmm: --mmm-unused=remove: removed nothing: not every test ran (2 deselected*"])
    if xdist_available():
        refused = run(suite, "--mmm-unused=remove", "-k", "test_same", "-n", "2")
        refused.stdout.fnmatch_lines(["mmm: --mmm-unused=remove: removed nothing: not every test ran (-k chose the tests)"])
    named = run(suite, "--mmm-unused=remove", "test_images.py")
    named.stdout.fnmatch_lines(["mmm: --mmm-unused=remove: removed nothing: not every test ran "
                                "(the command line named the tests to run: test_images.py)"])
    assert (baseline / "old" / "gone.png").is_file()
    removed = run(suite, "--mmm-unused=remove")
    removed.assert_outcomes(passed=2, failed=1)
    removed.stdout.fnmatch_lines(["mmm: removed 1 unused reference images"])
    assert sorted(p.name for p in baseline.rglob("*.png")) == ["square.png"]


def xdist_available():
    try:
        import xdist  # noqa: F401
    except ImportError:
        return False
    return True


needs_xdist = pytest.mark.skipif(not xdist_available(),
                                 reason="pytest-xdist is not installed (Debian: python3-pytest-xdist)")


@needs_xdist
def test_xdist_workers_hashes_all_reach_the_hash_library(pytester, monkeypatch):
    monkeypatch.delenv("CI", raising=False)
    pytester.makepyfile(test_many=MANY_FILE)
    out = pytester.path / "made.json"
    result = run(pytester, "-n", "2", "--mmm-generate-hash-library", str(out))
    result.assert_outcomes(passed=4)
    assert json.loads(out.read_text()) == {"many_%d" % v: mmm.pixel_hash(many_reference(v)) for v in (10, 20, 30, 40)}
    result.stdout.fnmatch_lines(["mmm: 4 hashed, 0 compared"])


@needs_xdist
def test_xdist_one_report_names_the_failures_of_every_worker(pytester, monkeypatch):
    monkeypatch.delenv("CI", raising=False)
    # Two files with one failure each; --dist loadfile gives each idle worker a file of its own.
    pytester.makepyfile(test_first=MANY_FILE.replace("[10, 20, 30, 40]", "[10, 20]"),
                        test_second=MANY_FILE.replace("[10, 20, 30, 40]", "[30, 40]"))
    (pytester.path / "mmm-baseline").mkdir()
    for value, stored in ((10, 11), (20, 20), (30, 31), (40, 40)):
        mmm.write_image(pytester.path / "mmm-baseline" / ("many_%d.png" % value), many_reference(stored))
    result = run(pytester, "-n", "2", "--dist", "loadfile")
    result.assert_outcomes(passed=2, failed=2)
    result.stdout.fnmatch_lines(["mmm: 4 compared, 2 failed (report: *report.html)"])
    assert {(pytester.path / "worker-10").read_text(), (pytester.path / "worker-30").read_text()} == {"gw0", "gw1"}
    html = (pytester.path / "mmm-results" / "report.html").read_text()
    assert "pytest (mmm.pytest_plugin): 2 of 4 comparisons failed" in html
    assert "many_10/diff.png" in html and "many_30/diff.png" in html
    statuses = {c["name"]: c["status"] for c in summary(pytester.path)["comparisons"]}
    assert statuses == {"many_10": "failed", "many_20": "passed", "many_30": "failed", "many_40": "passed"}


def test_two_jobs_results_merge_into_one_report_with_mmm_golden_merge(pytester, monkeypatch, mmm_exe):
    """Two CI jobs each run part of the tests into their own results folder, with --junitxml
    inside it; `mmm golden merge` joins their summaries, JUnit files and images."""
    import subprocess
    monkeypatch.delenv("CI", raising=False)
    pytester.makepyfile(test_jobs="""
import numpy

def image(value):
    pixels = numpy.zeros((6, 6, 4), numpy.uint8)
    pixels[..., 3] = 255
    pixels[2, 2, 0] = value
    return pixels

def test_a(mmm_image):
    mmm_image.check("a", image(0))

def test_b(mmm_image):
    mmm_image.check("b", image(VALUE))

def test_c(mmm_image):
    mmm_image.check("c", image(0))
""".replace("VALUE", "0"))
    run(pytester, "--mmm-generate").assert_outcomes(passed=3)
    (pytester.path / "test_jobs.py").write_text((pytester.path / "test_jobs.py").read_text().replace(
        'check("b", image(0))', 'check("b", image(7))'))
    jobs = []
    for k, select in (("1", "test_a"), ("2", "test_b or test_c")):
        results = pytester.path / ("job" + k)
        run(pytester, "-k", select, "--mmm-results-dir", str(results), "--mmm-results-always",
            "--junitxml", str(results / "junit.xml"))
        jobs.append(str(results))
    merged = pytester.path / "merged"
    r = subprocess.run([mmm_exe, "golden", "merge", *jobs, "-o", str(merged)], capture_output=True, text=True)
    assert r.returncode == 1, r.stdout + r.stderr  # test_b failed
    assert "golden: merged 2 results folders: 1 of 3 failed, 3 comparisons" in r.stdout, r.stdout
    html = (merged / "index.html").read_text()
    assert "<h1>mmm golden merge: 1 of 3 comparisons failed</h1>" in html
    assert "pytest --mmm-generate &#39;test_jobs.py::test_b&#39;" in html
    junit = (merged / "junit.xml").read_text()
    assert 'name="pytest" tests="3" failures="1" errors="0" skipped="0"' in junit, junit
    assert (merged / "b" / "diff.png").is_file() and (merged / "a" / "actual.png").is_file()
