# The Python module's pytest suites (docs/python.md), each a ctest test: PYTHONPATH is the build's
# python/ directory, GRASPSIM_BIN the CLI they compare answers with. The trial and results suites
# share one trial pair (conftest.py), so they run as one test.
if(NOT GRASPSIM_BUILD_PYTHON)
  return()  # turned off on purpose (-DGRASPSIM_WITH_PYTHON=OFF), or a sanitizer build
endif()
# Asked for but not buildable: a failing test says so, rather than a silent skip in CI.
if(NOT TARGET graspsim_python)
  add_test(NAME python.module
           COMMAND sh -c "echo 'python.module: the Python module was not built (pybind11-dev, python3-dev: see the configure warning)' >&2; exit 1")
  return()
endif()
set(GRASPSIM_PYTEST ${GRASPSIM_PYTHON} -m pytest -q -p no:cacheprovider)
function(graspsim_python_test name)
  # Each suite's own temporary directory under the build: parallel pytest runs never share one.
  add_test(NAME python.${name} COMMAND ${GRASPSIM_PYTEST} --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest-${name} ${ARGN}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.${name} PROPERTIES LABELS python TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${GRASPSIM_PYTHON_DIR};GRASPSIM_BIN=$<TARGET_FILE:graspsim>;PYTHONDONTWRITEBYTECODE=1")
endfunction()
graspsim_python_test(scene test_scene.py)
graspsim_python_test(simulator test_simulator.py)
graspsim_python_test(sensors test_sensors.py)
graspsim_python_test(quality test_quality.py)
graspsim_python_test(trial test_trial.py test_results.py)
graspsim_python_test(example test_example.py)
