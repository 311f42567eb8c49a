# The installable CMake package (docs/cmake-package.md): install the build into a fresh prefix under
# the build tree, then configure, build and run tests/install/outside_project against it with
# find_package(graspsim). About a minute: the outside project compiles one file and links the
# static libraries.
# With the Python module built, the installed package is imported from the prefix as well.
set(_graspsim_python_check "")
if(TARGET graspsim_python)
  set(_graspsim_python_check -DPYTHON=${GRASPSIM_PYTHON} -DPYTHON_DIR=${GRASPSIM_PYTHON_INSTALL_DIR})
endif()
add_test(NAME install.outside_project
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix
                 ${_graspsim_python_check}
                 -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/outside_project -DWORK=${CMAKE_CURRENT_BINARY_DIR}/outside_build
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_outside_project.cmake)
set_tests_properties(install.outside_project PROPERTIES TIMEOUT 600 LABELS install)
