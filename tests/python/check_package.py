"""python.package: the package as a user gets it from pip, in venvs of their own.

1. `pip wheel` (no build isolation, no index) in venv A from the source tree makes a wheel.
2. The wheel installs into a fresh venv B; there `import mmm` is B's copy, it renders
   cube_t050 to its golden's pixel hash, and B's `python -m pytest` finds the plugin through
   its entry point (the fixture mmm_image passes against a baseline made for the test).
3. A second clone (a copy of the source tree) builds and installs with pip's build isolation
   (`--no-index --find-links` Debian's wheel files: only the declared build requirements are
   there) into venv C, for C's interpreter. It shares no build folder with step 1 (the old fixed
   folder failed here: CMake refused a cache made for another source tree), and C imports it.
Nothing is left in the source trees or in the temporary folder (TMPDIR is the scratch folder).

Usage: check_package.py SOURCE_DIR SCRATCH_DIR GOLDEN_SCENE_DIR
"""
import os
import pathlib
import shutil
import subprocess
import sys
import textwrap

SOURCE, SCRATCH, GOLDEN = (pathlib.Path(a).resolve() for a in sys.argv[1:4])
# golden/cube_t050/expected.png's pixels, as mmm.pixel_hash gives them.
CUBE_HASH = "2014b1398b0b8b4534b4ac404221d729edc57ae449c8905f0fb0a81d516533e0"
DEBIAN_WHEELS = "/usr/share/python-wheels"
TMP = SCRATCH / "tmp"


def run(*command, cwd=None, tmp=TMP):
    print("python.package:", " ".join(map(str, command)), flush=True)
    done = subprocess.run([str(c) for c in command], cwd=cwd, env=dict(os.environ, TMPDIR=str(tmp)),
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if done.returncode != 0:
        sys.exit("python.package: failed (exit %d):\n%s" % (done.returncode, done.stdout))
    return done.stdout


def venv(name):
    # Debian's numpy and pytest are seen through the system site packages (there is no index).
    run(sys.executable, "-m", "venv", "--system-site-packages", SCRATCH / name)
    return SCRATCH / name / "bin" / "python"


def copy_source(target):
    """A second clone: the source tree without its build folders."""
    shutil.copytree(SOURCE, target, ignore=shutil.ignore_patterns(".git", "build", "__pycache__"))


def check_render(python, prefix):
    out = run(python, "-c", textwrap.dedent("""
        import pathlib, sys
        import mmm
        package = pathlib.Path(mmm.__file__).resolve()
        assert pathlib.Path(sys.argv[1]).resolve() in package.parents, (package, sys.argv[1])
        image = mmm.render(pathlib.Path(sys.argv[2]) / "scene.json")
        print("render", image.shape[1], image.shape[0], mmm.pixel_hash(image))
        """), prefix, GOLDEN)
    if CUBE_HASH not in out:
        sys.exit("python.package: %s rendered other pixels than cube_t050's golden:\n%s" % (prefix, out))


def check_plugin(python, prefix):
    tests = SCRATCH / "plugin_tests"
    (tests / "baseline").mkdir(parents=True)
    shutil.copyfile(GOLDEN / "expected.png", tests / "baseline" / "cube.png")
    (tests / "test_cube.py").write_text(textwrap.dedent("""
        import mmm

        def test_cube(mmm_image):
            mmm_image.check("cube", mmm.render(%r))
        """ % str(GOLDEN / "scene.json")))
    out = run(python, "-m", "pytest", "-p", "no:cacheprovider", "--mmm-baseline-dir", tests / "baseline",
              "--mmm-results-dir", tests / "results", "-q", tests / "test_cube.py", cwd=tests)
    # The fixture exists only when the entry point loaded the plugin (there is no conftest.py).
    if "1 passed" not in out:
        sys.exit("python.package: %s's pytest did not run the plugin's check:\n%s" % (prefix, out))


def clone_tmp(clone):
    """The second clone's temporary folder: where TMP is relative to the source tree, so that the
    paths from its build folder to its sources are the first build's and ccache (with the paths
    relative, setup.py) reuses the objects instead of compiling everything again."""
    try:
        return clone / TMP.relative_to(SOURCE)
    except ValueError:
        return SCRATCH / "tmp_second_clone"


def check_nothing_left(*sources_and_tmps):
    for source, tmp in sources_and_tmps:
        for left in ("python/build", "python/mmm.egg-info", "python/dist", "python/__pycache__",
                     "python/mmm/__pycache__"):
            if (source / left).exists():
                sys.exit("python.package: the build wrote %s" % (source / left))
        if any(tmp.iterdir()):
            sys.exit("python.package: the build left %s in the temporary folder" % sorted(tmp.iterdir()))


def main():
    shutil.rmtree(SCRATCH, ignore_errors=True)
    TMP.mkdir(parents=True)
    a = venv("venv_a")
    log = run(a, "-m", "pip", "wheel", "-v", "--no-deps", "--no-build-isolation", "--no-index",
              "-w", SCRATCH / "dist", SOURCE / "python")
    if "mmm build: cmake --build" not in log or "pip-wheel-" not in log:
        sys.exit("python.package: pip -v did not show the CMake build in pip's folder:\n" + log)
    wheels = list((SCRATCH / "dist").glob("mmm-*.whl"))
    assert len(wheels) == 1, wheels

    b = venv("venv_b")
    run(b, "-m", "pip", "install", "--no-index", wheels[0])
    check_render(b, SCRATCH / "venv_b")
    check_plugin(b, SCRATCH / "venv_b")

    clone = SCRATCH / "second_clone"
    copy_source(clone)
    tmp = clone_tmp(clone)
    tmp.mkdir(parents=True)
    c = venv("venv_c")
    run(c, "-m", "pip", "install", "--no-index", "--find-links", DEBIAN_WHEELS, clone / "python", tmp=tmp)
    check_render(c, SCRATCH / "venv_c")
    check_nothing_left((SOURCE, TMP), (clone, tmp))
    print("python.package: built a wheel, installed it into a second venv (render hash and pytest "
          "plugin good) and built a second clone with build isolation into a third venv")


main()
