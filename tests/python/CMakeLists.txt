# The Python tests (pytest) against the module in the build tree: python.pytest. Skipped (with
# the reason) when the module is not built or the interpreter lacks numpy or pytest.
set(reason "")
if(NOT MMM_BUILD_PYTHON)
  set(reason "MMM_BUILD_PYTHON is OFF")
elseif(NOT MMM_PYTHON_BUILT)
  set(reason "the Python module is not built (see the python: message of the configure step)")
else()
  execute_process(COMMAND ${MMM_PYTHON_EXECUTABLE} -c "import numpy, pytest"
    RESULT_VARIABLE missing OUTPUT_QUIET ERROR_QUIET)
  if(missing)
    set(reason "${MMM_PYTHON_EXECUTABLE} cannot import numpy and pytest (Debian: python3-numpy python3-pytest)")
  endif()
endif()
if(reason)
  message(STATUS "python tests: skipped: ${reason}")
  add_test(NAME python.pytest COMMAND ${CMAKE_COMMAND} -E echo "python.pytest skipped: ${reason}")
  set_tests_properties(python.pytest PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: " LABELS python)
  return()
endif()

# No __pycache__ or .pytest_cache is left in the source tree.
add_test(NAME python.pytest
  COMMAND ${MMM_PYTHON_EXECUTABLE} -m pytest -p no:cacheprovider -q ${CMAKE_CURRENT_SOURCE_DIR}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set(env "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "MMM_EXE=$<TARGET_FILE:mmm>" "PYTHONDONTWRITEBYTECODE=1")
if(TARGET mmm_oiio)
  # The process is python3, not mmm: the readers find the OpenImageIO module through this.
  list(APPEND env "MMM_MODULE_DIR=$<TARGET_FILE_DIR:mmm_oiio>")
endif()
set_tests_properties(python.pytest PROPERTIES ENVIRONMENT "${env}" LABELS python TIMEOUT 900)

# `cmake --install` puts a working package where MMM_PYTHON_INSTALL_DIR says.
add_test(NAME python.install
  COMMAND ${CMAKE_COMMAND}
    -DMMM_BUILD_DIR=${CMAKE_BINARY_DIR}
    -DMMM_SCRATCH=${CMAKE_CURRENT_BINARY_DIR}/scratch
    -DMMM_PYTHON=${MMM_PYTHON_EXECUTABLE}
    -DMMM_PYTHON_INSTALL_DIR=${MMM_PYTHON_INSTALL_DIR}
    -DMMM_GOLDEN_SCENE=${PROJECT_SOURCE_DIR}/golden/cube_t050
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_install.cmake)
set_tests_properties(python.install PROPERTIES LABELS "python;install" TIMEOUT 600
  PASS_REGULAR_EXPRESSION "installed mmm from ${MMM_PYTHON_INSTALL_DIR}/mmm rendered cube_t050 exactly")

# The package as pip builds it (tests/python/check_package.py): a wheel from `pip wheel`, installed
# into a fresh venv, renders a golden and its pytest finds the plugin; a second clone builds with
# pip's build isolation into another venv. Two full builds of the extension (a few minutes even
# with ccache), so it has a label of its own: `ctest -L python-package`, `-LE python-package`.
execute_process(COMMAND ${MMM_PYTHON_EXECUTABLE} -c "import venv, ensurepip, setuptools, wheel"
  RESULT_VARIABLE package_tools_missing OUTPUT_QUIET ERROR_QUIET)
if(package_tools_missing OR NOT EXISTS /usr/share/python-wheels)
  add_test(NAME python.package COMMAND ${CMAKE_COMMAND} -E echo
    "python.package skipped: needs venv, setuptools, wheel and their wheel files (tools/install-deps.sh, python package group)")
  set_tests_properties(python.package PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: " LABELS "python;python-package")
else()
  add_test(NAME python.package
    COMMAND ${MMM_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_package.py ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/package ${PROJECT_SOURCE_DIR}/golden/cube_t050)
  # No PYTHONDONTWRITEBYTECODE here: the check proves that the build writes nothing into python/.
  set_tests_properties(python.package PROPERTIES LABELS "python;python-package" TIMEOUT 1200
    PASS_REGULAR_EXPRESSION "python.package: built a wheel, installed it into a second venv")
endif()
