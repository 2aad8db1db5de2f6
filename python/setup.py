"""The build of the mmm package (pyproject.toml has its metadata): CMake configures the
repository above this folder for the interpreter that runs the build and builds only the
extension _mmm and the OpenImageIO format module (shipped beside it). Every file the build makes
goes to a new folder of its own (scratch_folder), removed at the end: never into the source tree
or a folder another build shares. Needs cmake, ninja and the libraries tools/install-deps.sh
installs. There is no source distribution: python/ alone cannot build."""
import atexit
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = pathlib.Path(__file__).resolve().parent
REPO = HERE.parent
if not (REPO / "CMakeLists.txt").is_file():  # e.g. a source distribution of python/ alone
    sys.exit("mmm: the package builds from the repository (python/ inside a clone): pip install ./python")
VERSION = re.search(r"project\(mmm VERSION ([0-9.]+)", (REPO / "CMakeLists.txt").read_text()).group(1)


def scratch_folder():
    """A new folder for this build. For a wheel, setuptools' backend names a temporary folder of
    its own inside the folder pip asked for the wheel in (pip's temporary folder) as bdist_wheel's
    --dist-dir, and removes it afterwards: the scratch folder goes there. Otherwise (the metadata
    step, setup.py run by hand) it is a temporary folder of the system's."""
    parent = None
    if "--dist-dir" in sys.argv[:-1]:
        parent = sys.argv[sys.argv.index("--dist-dir") + 1]
    made = tempfile.mkdtemp(prefix="mmm-build-", dir=parent)
    atexit.register(shutil.rmtree, made, ignore_errors=True)
    return pathlib.Path(made)


SCRATCH = scratch_folder()


def run(command):
    # Shown by `pip -v`; without -v pip hides it, and its spinner turns with each line.
    print("mmm build: " + " ".join(command), flush=True)
    subprocess.check_call(command)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = SCRATCH / "cmake"
        print("mmm build: CMake builds the extension for %s in %s (a few minutes; `pip -v` shows "
              "each step)" % (sys.executable, build), flush=True)
        run(["cmake", "-S", str(REPO), "-B", str(build), "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
             "-DMMM_BUILD_TESTS=OFF", "-DMMM_BUILD_BENCH=OFF", "-DMMM_BUILD_PYTHON=ON",
             "-DPython_EXECUTABLE=" + sys.executable])
        if not (build / "python" / "CMakeFiles" / "_mmm.dir").is_dir():
            sys.exit("mmm build: CMake did not set up the extension; its `python:` line above says why "
                     "(pybind11-dev and python3-dev are needed; tools/install-deps.sh installs them)")
        targets = ["_mmm"]
        # The OpenImageIO format module is built where OpenImageIO is found (MMM_LOADERS_OIIO_MODULE).
        if (build / "imageio" / "oiio_module" / "CMakeFiles" / "mmm_oiio.dir").is_dir():
            targets.append("mmm_oiio")
        run(["cmake", "--build", str(build), "--target", *targets])
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        built = next((build / "python" / "mmm").glob("_mmm*.so"))
        shutil.copyfile(built, target)
        module = next(build.rglob("mmm_oiio.so"), None)
        if module is not None:  # mmm/__init__.py points the readers at it
            shutil.copyfile(module, target.parent / "mmm_oiio.so")


setup(
    version=VERSION,
    packages=["mmm"],
    ext_modules=[Extension("mmm._mmm", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": str(SCRATCH / "build")}, "egg_info": {"egg_base": str(SCRATCH)}},
)
