"""setuptools' build backend, with every file the build makes kept in one scratch folder of its
own: a new folder inside the folder the wheel is asked for (pip's temporary folder), removed when
the wheel is made. So nothing is written into the source tree, and no two builds (another clone,
another interpreter, the same one again) share a CMake cache. setup.py reads the folder from
MMM_BUILD_SCRATCH."""
import os
import tempfile

from setuptools import build_meta as _setuptools
from setuptools.build_meta import *  # noqa: F401,F403 (the other hooks are setuptools' own)


def _in_scratch(hook, directory, *args):
    os.makedirs(directory, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="mmm-build-", dir=directory) as scratch:
        os.environ["MMM_BUILD_SCRATCH"] = scratch
        try:
            return hook(directory, *args)
        finally:
            del os.environ["MMM_BUILD_SCRATCH"]


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    return _in_scratch(_setuptools.build_wheel, wheel_directory, config_settings, metadata_directory)


def prepare_metadata_for_build_wheel(metadata_directory, config_settings=None):
    return _in_scratch(_setuptools.prepare_metadata_for_build_wheel, metadata_directory, config_settings)


def build_sdist(sdist_directory, config_settings=None):
    # python/ alone is not buildable: setup.py builds the C++ sources of the repository above it.
    raise RuntimeError("mmm has no source distribution: the package is built from the repository "
                       "(pip install ./python, or pip wheel ./python for a wheel); see python/README.md")
