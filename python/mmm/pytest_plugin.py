"""pytest plugin: compare rendered images with reference images or with a hash library.

Enable it with ``-p mmm.pytest_plugin`` or ``pytest_plugins = ["mmm.pytest_plugin"]`` in a
conftest.py (a pip install registers it as a ``pytest11`` entry point). A test asks for the
``mmm_image`` fixture and calls ``check``::

    def test_cube(mmm_image):
        mmm_image.check(mmm.render("cube.json"), fail=1 / 255)   # named after the test
        mmm_image.check("cube_top", mmm.render("top.json"))       # named explicitly

``check([name,] image, **tolerances)`` compares ``image`` (an array or an image file) with
``BASELINE/name.png`` by ``mmm.diff`` with the given thresholds (idiff's names and defaults:
fail, failpercent, warn, warnpercent, hardfail, hardwarn; mask); ``why="..."`` gives the reason
for them, which the report shows beside them. Without a name, the name is the
test's id: module path, class, function and parametrization joined by ".", other characters than
letters, digits, "_", "." and "-" replaced by "_" (and then a hash of the id appended, so two
tests never share a name); the second check of a test adds "-2", the third "-3".

On a failure the test fails naming the report; the expected, actual and difference images are
written to ``RESULTS/name/``. At the end of the run one ``report.html`` (the report ``mmm golden
check`` writes, titled "pytest (mmm.pytest_plugin)", each failure with its tolerances, their why
and the ``pytest --mmm-generate NODEID`` command that accepts it) and ``summary.json`` (every
comparison: name, test, status, mmm.diff's numbers, the pixel hash, the images written, the
tolerance, why and accept command; ``mmm golden merge`` joins the results folders of several
jobs) are written to the results folder when a comparison failed
or with ``--mmm-results-always``. A run first removes what the previous run wrote there (the
files that summary.json, marked as the plugin's, lists), nothing else. Under pytest-xdist every
worker's results reach the controller, which alone writes the report, the summary and the hash
library. The terminal summary says what happened, e.g. ``mmm: 1 generated, 2 compared, 1 failed
(report: PATH)``.

Options (ini options in brackets; a command-line option overrides its ini option; ini paths
are relative to the ini file's folder, command-line paths to the current folder):
  --mmm-baseline-dir DIR            [mmm_baseline_dir] the references (default: mmm-baseline
                                    under pytest's rootdir)
  --mmm-results-dir DIR             [mmm_results_dir] failures and the report (default:
                                    mmm-results under rootdir)
  --mmm-generate                    write the references instead of comparing (unchanged pixels
                                    leave the file alone); refused when the environment
                                    variable CI is set to anything but "" "false" "0"
  --mmm-hash-library FILE           [mmm_hash_library] a JSON object {name: SHA-256 of the
                                    pixels (mmm.pixel_hash)}: the hash decides; on a mismatch
                                    the reference image, when there is one, is compared only
                                    to make the report
  --mmm-generate-hash-library FILE  write the hashes of every image checked to FILE at the end;
                                    needs no reference images (a reference that exists is
                                    still compared)
  --mmm-results-always              write the images, the report and the summary for passing
                                    comparisons too
  --mmm-unused [remove]             list the reference images no check of this run used, or
                                    remove them; only meaningful when every test ran, so
                                    remove is refused when tests were deselected or named on
                                    the command line, or the run was interrupted
  [mmm_default_fail, mmm_default_failpercent, mmm_default_warn, mmm_default_warnpercent,
   mmm_default_hardfail, mmm_default_hardwarn]: default tolerances, a number or a fraction
                                    such as 1/255; a check's own arguments override them
"""
import fractions
import hashlib
import json
import os
import re
import tempfile

import pytest

import mmm

_NAME = re.compile(r"[A-Za-z0-9_.-]+(/[A-Za-z0-9_.-]+)*")
_TOLERANCES = ("fail", "failpercent", "warn", "warnpercent", "hardfail", "hardwarn", "mask")
_DEFAULTABLE = _TOLERANCES[:-1]
_PROPERTY = "mmm"  # the user_properties key that carries a check's record to the controller
_REPORT = "report.html"
_SUMMARY = "summary.json"
_WRITER = "mmm.pytest_plugin"  # summary.json's "written_by": proves the results folder's files are ours


def pytest_addoption(parser):
    group = parser.getgroup("mmm", "image comparison with mmm")
    group.addoption("--mmm-baseline-dir", metavar="DIR", help="reference images (default: ROOTDIR/mmm-baseline)")
    group.addoption("--mmm-results-dir", metavar="DIR", help="failed comparisons (default: ROOTDIR/mmm-results)")
    group.addoption("--mmm-generate", action="store_true", help="write the references instead of comparing")
    group.addoption("--mmm-hash-library", metavar="FILE", help="JSON file of {name: pixel SHA-256}; the hash decides")
    group.addoption("--mmm-generate-hash-library", metavar="FILE", help="write the hashes of the checked images")
    group.addoption("--mmm-results-always", action="store_true",
                    help="write images, report and summary for passing comparisons too")
    group.addoption("--mmm-unused", nargs="?", const="list", choices=("list", "remove"), metavar="remove",
                    help="list (or remove) reference images no check used in this run")
    parser.addini("mmm_baseline_dir", "reference images (default: ROOTDIR/mmm-baseline)")
    parser.addini("mmm_results_dir", "failed comparisons and the report (default: ROOTDIR/mmm-results)")
    parser.addini("mmm_hash_library", "JSON file of {name: pixel SHA-256}; the hash decides")
    for tolerance in _DEFAULTABLE:
        parser.addini("mmm_default_" + tolerance, "default %s of mmm_image.check (e.g. 1/255)" % tolerance)


def running_under_ci(environ=os.environ):
    """True when the environment variable CI says so (set, and not "", "false" or "0")."""
    return environ.get("CI", "").strip().lower() not in ("", "false", "0")


def _is_xdist_worker(config):
    return hasattr(config, "workerinput")


def pytest_configure(config):
    if config.getoption("--mmm-generate") and running_under_ci():
        raise pytest.UsageError(
            "--mmm-generate: refused under CI (CI=%s): references are made on a developer's machine, "
            "looked at and committed; run without --mmm-generate, or unset CI" % os.environ["CI"])
    state = _Session(config)
    config.stash[_SESSION] = state
    config.pluginmanager.register(state, "mmm-session")


def pytest_sessionstart(session):
    state = session.config.stash[_SESSION]
    if state.is_controller:
        state.clear_previous_results()


def pytest_deselected(items):
    if items:
        items[0].config.stash[_SESSION].deselected += len(items)


def pytest_sessionfinish(session, exitstatus):
    state = session.config.stash[_SESSION]
    if state.is_controller:
        state.finish(session, exitstatus)


def pytest_terminal_summary(terminalreporter, config):
    state = config.stash.get(_SESSION, None)
    if state is not None and state.is_controller:
        for line in state.summary_lines:
            terminalreporter.write_line(line)


class _Session:
    """The plugin's state for one pytest process: the options, the hash library, and on the
    controller every check's record."""

    def __init__(self, config):
        self.is_controller = not _is_xdist_worker(config)
        self.baseline_dir = _path_option(config, "--mmm-baseline-dir", "mmm_baseline_dir", "mmm-baseline")
        self.results_dir = _path_option(config, "--mmm-results-dir", "mmm_results_dir", "mmm-results")
        self.generate = config.getoption("--mmm-generate")
        self.hash_library_path = _path_option(config, "--mmm-hash-library", "mmm_hash_library", None)
        self.hash_library = _read_hash_library(self.hash_library_path) if self.hash_library_path else None
        self.generate_hash_path = config.getoption("--mmm-generate-hash-library")
        self.results_always = config.getoption("--mmm-results-always")
        self.unused = config.getoption("--mmm-unused")
        self.default_tolerances = _default_tolerances(config)
        self.deselected = 0
        self.summary_lines = []
        self.records = []  # the controller's: every check of the session

    def pytest_runtest_logreport(self, report):
        """Collects the checks' records from each test's last report: in the one process, or on
        xdist's controller, which receives every worker's reports."""
        if report.when != "teardown" or not self.is_controller:
            return
        for key, value in report.user_properties:
            if key == _PROPERTY:
                self.records.append(json.loads(value))

    def report_path(self):
        return os.path.join(self.results_dir, _REPORT)

    def clear_previous_results(self):
        """Removes the files the previous run listed in summary.json, then the folders this
        leaves empty: never a file the plugin did not write."""
        summary = os.path.join(self.results_dir, _SUMMARY)
        try:
            with open(summary, encoding="utf-8") as f:
                previous = json.load(f)
        except (OSError, ValueError):
            return
        if not isinstance(previous, dict) or previous.get("written_by") != _WRITER:
            return  # someone else's summary.json: the folder is not the plugin's
        written = previous.get("written")
        written = written if isinstance(written, list) else []
        folders = set()
        for relative in written + [_REPORT, _SUMMARY]:
            parts = relative.split("/") if isinstance(relative, str) else [".."]
            if not _NAME.fullmatch(relative or "") or ".." in parts:
                continue  # not a name the plugin writes
            path = os.path.join(self.results_dir, *parts)
            if os.path.isfile(path) and not os.path.islink(path):
                os.unlink(path)
            folders.update(os.path.join(self.results_dir, *parts[:i]) for i in range(len(parts)))
        for folder in sorted(folders, key=len, reverse=True):
            try:
                os.rmdir(folder)
            except OSError:
                pass  # not empty: something else lives there

    def finish(self, session, exitstatus):
        records = self.records
        if self.generate_hash_path:
            hashes = {r["name"]: r["hash"] for r in records}
            _write_text(self.generate_hash_path, json.dumps(dict(sorted(hashes.items())), indent=2) + "\n")
        wrote_report = self._write_report(records)
        if records:  # a suite that never checks an image (the plugin installed for all) hears nothing
            self.summary_lines.append(_summary_line(records, self.report_path() if wrote_report else None))
        if self.generate_hash_path:
            self.summary_lines.append("mmm: hash library %s: %d images" % (self.generate_hash_path, len(hashes)))
        if self.unused:
            self._unused(session, exitstatus, {r["name"] for r in records})

    def _write_report(self, records):
        compared = [r for r in records if r["status"] in ("passed", "failed")]
        failed = [r for r in compared if r["status"] == "failed"]
        if not failed and not (self.results_always and compared):
            return False
        os.makedirs(self.results_dir, exist_ok=True)
        passed = [_passed_entry(r) for r in compared if r["status"] == "passed" and r["images"].get("actual")]
        html = mmm._mmm.report_html([_report_entry(r, self.baseline_dir) for r in failed], len(compared), passed,
                                    _report_page())
        _write_text(self.report_path(), html)
        written = sorted({path for r in records for path in r["images"].values()})
        _write_text(os.path.join(self.results_dir, _SUMMARY),
                    json.dumps({"written_by": _WRITER, "comparisons": [_public(r) for r in records],
                                "written": written}, indent=2, allow_nan=False) + "\n")
        return True

    def _unused(self, session, exitstatus, used):
        unused = []
        for folder, _, files in os.walk(self.baseline_dir):
            for file in files:
                if file.endswith(".png"):
                    name = os.path.relpath(os.path.join(folder, file[:-4]), self.baseline_dir).replace(os.sep, "/")
                    if name not in used:
                        unused.append(name)
        unused.sort()
        lines = self.summary_lines
        lines.append("mmm: %d reference images in %s no check used in this run "
                     "(meaningful only when every test ran)%s" % (len(unused), self.baseline_dir, ":" if unused else ""))
        lines.extend("  " + name + ".png" for name in unused)
        if self.unused != "remove" or not unused:
            return
        why_not = self._why_not_every_test_ran(session, exitstatus)
        if why_not:
            lines.append("mmm: --mmm-unused=remove: removed nothing: not every test ran (%s)" % why_not)
            return
        for name in unused:
            os.unlink(os.path.join(self.baseline_dir, *name.split("/")) + ".png")
        lines.append("mmm: removed %d unused reference images" % len(unused))


    def _why_not_every_test_ran(self, session, exitstatus):
        config = session.config
        if self.deselected:
            return "%d deselected" % self.deselected
        # Under xdist the workers deselect and the controller is not told: the options say it.
        for option, flag in (("keyword", "-k"), ("markexpr", "-m"), ("deselect", "--deselect"), ("lf", "--lf")):
            if config.getoption(option, None):
                return flag + " chose the tests"
        # Test paths on the command line choose a part of the suite (testpaths or the folder is all of it).
        if getattr(config, "args_source", None) == pytest.Config.ArgsSource.ARGS:
            return "the command line named the tests to run: " + " ".join(config.args)
        if session.shouldstop or session.shouldfail or exitstatus not in (pytest.ExitCode.OK, pytest.ExitCode.TESTS_FAILED):
            return "the run was interrupted or could not collect every test (exit status %d)" % int(exitstatus)
        return ""


_SESSION = pytest.StashKey[_Session]()


def _path_option(config, option, ini, default):
    """The command line's path (relative to the current folder), else the ini file's (relative
    to its folder), else `default` under the rootdir (None: no default)."""
    value = config.getoption(option)
    if value:
        return os.path.abspath(value)
    value = config.getini(ini)
    if value:
        base = config.inipath.parent if config.inipath else config.rootpath
        return os.path.abspath(os.path.join(str(base), value))
    return os.path.abspath(os.path.join(str(config.rootpath), default)) if default else None


def _default_tolerances(config):
    defaults = {}
    for tolerance in _DEFAULTABLE:
        text = config.getini("mmm_default_" + tolerance)
        if not text:
            continue
        try:
            defaults[tolerance] = float(fractions.Fraction(text.strip()))
        except (ValueError, ZeroDivisionError):
            raise pytest.UsageError("mmm_default_%s: %r is not a number or a fraction such as 1/255" % (tolerance, text))
    return defaults


def _read_hash_library(path):
    try:
        with open(path, encoding="utf-8") as f:
            library = json.load(f)
    except (OSError, ValueError) as e:
        raise pytest.UsageError("--mmm-hash-library: %s: %s" % (path, e))
    if not isinstance(library, dict) or not all(
            isinstance(v, str) and re.fullmatch(r"[0-9a-f]{64}", v) for v in library.values()):
        raise pytest.UsageError("--mmm-hash-library: %s: expected a JSON object of name: SHA-256 hex digest" % path)
    return library


def _current_umask():
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def _write_text(path, text):
    """Writes text to path through a temporary file in the same folder (never half a file),
    with the permissions open() would give (0666 less the umask), not mkstemp's 0600."""
    folder = os.path.dirname(os.path.abspath(path))
    fd, temporary = tempfile.mkstemp(dir=folder, prefix=".mmm-", suffix=".tmp")
    try:
        os.fchmod(fd, 0o666 & ~_current_umask())
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(temporary, path)
    except BaseException:
        os.unlink(temporary)
        raise


def _report_entry(record, baseline_dir):
    entry = mmm._mmm.ReportEntry()
    entry.scene = record["name"]
    entry.description = record["test"]
    entry.reference_name = os.path.basename(record["reference"] or os.path.join(baseline_dir, record["name"] + ".png"))
    images = record["images"]
    entry.actual_image = images.get("actual", "")
    entry.expected_image = images.get("expected", "")
    entry.diff_image = images.get("diff", "")
    if record["state"] is not None:
        stats = mmm._mmm.DiffResult.__new__(mmm._mmm.DiffResult)
        stats.__setstate__(tuple(record["state"]))
        entry.compared = True
        entry.stats = stats
    if record["problem_in_report"]:
        entry.problem = record["problem"]
    entry.tolerance = record.get("tolerance") or ""
    entry.why = record.get("why") or ""
    entry.accept_command = record.get("accept") or ""
    return entry


def _report_page():
    page = mmm._mmm.ReportPage()
    page.made_by = "pytest (mmm.pytest_plugin)"
    page.what = "comparisons"
    page.rule = ("Each mmm_image.check compared the test's image with its reference by mmm.diff's rules, with the "
                 "tolerances shown under it; the pytest command under each failure writes the reference anew "
                 "(look at it before committing).")
    page.actual_label = "actual (the test's image)"
    return page


def describe_tolerances(tolerances):
    """The rule in one line, as `mmm golden check`'s report says it: "exact (...)" when nothing
    may differ, else the thresholds given ("fail 0.004, failpercent 0.1")."""
    given = {k: v for k, v in tolerances.items() if k in _DEFAULTABLE}
    if not given:
        return "mmm.diff's defaults (fail 1e-06, failpercent 0)"
    return ", ".join("%s %s" % (k, format(given[k], ".6g")) for k in _DEFAULTABLE if k in given)


def accept_command(node_id):
    """The command that makes this test's images its references: the plugin's generate flag."""
    return "pytest --mmm-generate '%s'" % node_id.replace("'", "'\\''")


def _public(record):
    """The record as summary.json shows it: without the DiffResult's state (a transport detail,
    whose infinite PSNR is not JSON), the numbers being in "numbers"."""
    return {key: value for key, value in record.items() if key != "state"}


def _passed_entry(record):
    entry = mmm._mmm.PassedEntry()
    entry.scene = record["name"]
    entry.description = record["test"]
    entry.image = record["images"]["actual"]
    return entry


def _summary_line(records, report):
    counts = {}
    for r in records:
        counts[r["status"]] = counts.get(r["status"], 0) + 1
    compared = counts.get("passed", 0) + counts.get("failed", 0)
    parts = ["%d %s" % (counts[s], s) for s in ("generated", "updated", "unchanged", "hashed") if counts.get(s)]
    parts.append("%d compared" % compared)
    if counts.get("failed"):
        parts.append("%d failed" % counts["failed"])
    return "mmm: " + ", ".join(parts) + (" (report: %s)" % report if report else "")


def default_name(node_id):
    """The name of a check that was given none: the test id's module path, classes, function
    and parametrization joined by "."; when other characters than the allowed ones had to be
    replaced, a hash of the id keeps the name unique."""
    path, _, rest = node_id.partition("::")
    module = path[:-3] if path.endswith(".py") else path
    *classes, function = rest.split("::") if rest else [""]
    base, bracket, parameters = function.partition("[")
    parts = [p for p in module.split("/") if p] + classes + [base]
    if bracket:
        parts.append(parameters[:-1] if parameters.endswith("]") else parameters)
    wanted = ".".join(parts)
    name = re.sub(r"[^A-Za-z0-9_.-]", "_", wanted)
    if name != wanted:
        name += "-" + hashlib.sha256(node_id.encode("utf-8")).hexdigest()[:8]
    return name


class ImageChecker:
    """What the ``mmm_image`` fixture gives a test: ``check([name,] image, **tolerances)``."""

    def __init__(self, session, item):
        self._session = session
        self._item = item
        self._node_id = item.nodeid
        self._unnamed = 0

    def reference_path(self, name):
        return os.path.join(self._session.baseline_dir, name + ".png")

    def check(self, name_or_image, image=None, **tolerances):
        """Compares ``image`` with the reference ``name`` (see the module's text); with one
        argument, that is the image and the name is the test's. Returns the
        :class:`mmm.DiffResult` when images were compared, else None."""
        if image is None:
            name, image = self._next_default_name(), name_or_image
        else:
            name = name_or_image
        why = tolerances.pop("why", "")
        unknown = sorted(set(tolerances) - set(_TOLERANCES))
        if unknown:
            raise TypeError("check() got unknown tolerances: " + ", ".join(unknown))
        if not isinstance(name, str) or not _NAME.fullmatch(name) or ".." in name.split("/"):
            raise ValueError("check(): the name %r must be letters, digits, '_', '.', '-' and '/' between parts" % name)
        tolerances = {**self._session.default_tolerances, **tolerances}
        actual = mmm._mmm.rgba8(os.fspath(image) if isinstance(image, os.PathLike) else image)
        record = {"name": name, "test": self._node_id, "status": None, "hash": mmm.pixel_hash(actual),
                  "reference": None, "problem": None, "problem_in_report": False, "images": {},
                  "state": None, "numbers": None, "tolerance": describe_tolerances(tolerances), "why": why,
                  "accept": accept_command(self._node_id)}
        try:
            return self._check(record, actual, tolerances)
        finally:
            self._item.user_properties.append((_PROPERTY, json.dumps(record)))

    def _next_default_name(self):
        self._unnamed += 1
        name = default_name(self._node_id)
        return name if self._unnamed == 1 else "%s-%d" % (name, self._unnamed)

    def _check(self, record, actual, tolerances):
        session = self._session
        name = record["name"]
        reference = self.reference_path(name)
        if session.generate:
            self._generate(record, actual, reference)
            return None
        if session.hash_library is not None:
            return self._check_hash(record, actual, reference, tolerances)
        if not os.path.exists(reference):
            if session.generate_hash_path:
                record["status"] = "hashed"  # a hash library is being made: no reference needed
                return None
            self._fail(record, actual, None, None,
                       "no reference %s; make it with pytest --mmm-generate and look at it before committing" % reference)
        result = self._compare(record, actual, reference, tolerances)
        if not result.passed:
            self._fail(record, actual, reference, result, _summary(result), in_report=False)
        record["status"] = "passed"
        self._record_numbers(record, reference, result)
        if session.results_always:
            self._write_images(record, actual, reference)
        return result

    def _generate(self, record, actual, reference):
        if os.path.exists(reference):
            if mmm.pixel_hash(mmm._mmm.rgba8(reference)) == record["hash"]:
                record["status"] = "unchanged"
                return
            record["status"] = "updated"
        else:
            record["status"] = "generated"
        os.makedirs(os.path.dirname(reference), exist_ok=True)
        mmm.write_image(reference, actual, png_compression=9)
        record["reference"] = reference

    def _compare(self, record, actual, reference, tolerances):
        try:
            return mmm.diff(reference, actual, **tolerances)
        except ValueError as e:  # the sizes differ
            self._fail(record, actual, reference, None, str(e))

    def _check_hash(self, record, actual, reference, tolerances):
        library = self._session.hash_library
        name = record["name"]
        expected_hash = library.get(name)
        if expected_hash == record["hash"]:
            record["status"] = "passed"
            if self._session.results_always:
                self._write_images(record, actual, reference if os.path.exists(reference) else None)
            return None
        what = ("no hash for %r in %s" % (name, self._session.hash_library_path) if expected_hash is None
                else "pixel hash %s, the library has %s" % (record["hash"], expected_hash))
        if not os.path.exists(reference):
            self._fail(record, actual, None, None, what)
        result = self._compare(record, actual, reference, tolerances)
        self._fail(record, actual, reference, result, what + "; against " + reference + ": " + _summary(result))

    @staticmethod
    def _record_numbers(record, reference, result):
        record["reference"] = reference
        if result is not None:
            record["state"] = list(result.__getstate__())
            record["numbers"] = json.loads(result.to_json())

    def _write_images(self, record, actual, reference):
        """Writes actual.png, and with a reference expected.png and (same size) diff.png, into
        RESULTS/name/; the record lists them relative to the results folder."""
        name = record["name"]
        folder = os.path.join(self._session.results_dir, name)
        os.makedirs(folder, exist_ok=True)
        images = record["images"]
        mmm.write_image(os.path.join(folder, "actual.png"), actual)
        images["actual"] = name + "/actual.png"
        if reference is not None:
            expected = mmm.read_image(reference, dtype="float32")
            mmm.write_image(os.path.join(folder, "expected.png"), reference)
            images["expected"] = name + "/expected.png"
            if expected.shape == actual.shape:
                mmm.write_image(os.path.join(folder, "diff.png"), mmm.difference_image(expected, actual))
                images["diff"] = name + "/diff.png"

    def _fail(self, record, actual, reference, result, problem, in_report=True):
        """Writes the images, records the failure for the report, then fails the test. The
        report shows `problem` unless `in_report` is false (a plain pixel difference, which
        its numbers show)."""
        record["status"] = "failed"
        record["problem"] = problem
        record["problem_in_report"] = in_report
        self._record_numbers(record, reference, result)
        self._write_images(record, actual, reference)
        pytest.fail("mmm: %s: %s\n  report: %s" % (record["name"], problem, self._session.report_path()),
                    pytrace=False)


def _summary(result):
    x, y, channel = result.max_at
    return "%d pixels differ (%.3g%%), max %.6g (%.4g/255) at (%d, %d, %s)" % (
        result.over_fail, result.over_fail_percent, result.max_diff, result.max_diff * 255, x, y, "RGBA"[channel])


@pytest.fixture
def mmm_image(request):
    """An :class:`ImageChecker` for this test."""
    return ImageChecker(request.config.stash[_SESSION], request.node)
