# cmake -DBUILD_DIR=... -DPREFIX=... -DSOURCE=... -DWORK=... -P run_outside_project.cmake
# Installs the build into PREFIX (a fresh directory), then configures, builds and runs the outside
# project against it with find_package(graspsim) and nothing of the source or build tree.
foreach(var BUILD_DIR PREFIX SOURCE WORK)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "${var} is not set")
  endif()
endforeach()

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "${what} failed (${code}):\n${out}\n${err}")
  endif()
  message(STATUS "${what}: ok")
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${PREFIX} ${WORK})
run("install into ${PREFIX}" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX})
foreach(file lib/cmake/graspsim/graspsimConfig.cmake lib/cmake/graspsim/graspsimConfigVersion.cmake
             include/graspsim/core/scene/model.h share/graspsim/assets/scenes/object_block.xml bin/graspsim)
  if(NOT EXISTS ${PREFIX}/${file})
    message(FATAL_ERROR "the install has no ${file}")
  endif()
endforeach()
# CMAKE_PREFIX_PATH names only the install: the package must bring everything the project needs.
run("configure the outside project" ${CMAKE_COMMAND} -S ${SOURCE} -B ${WORK} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_PREFIX_PATH=${PREFIX})
run("build the outside project" ${CMAKE_COMMAND} --build ${WORK} -j2)
# The installed helpers (the mesh importer) through GRASPSIM_BIN_DIR, not the build tree's.
run("run drop_on_table" ${CMAKE_COMMAND} -E env GRASPSIM_BIN_DIR=${PREFIX}/bin ${WORK}/drop_on_table)
message("${last_output}")

# The installed Python package: imported from the prefix, it uses the installed assets and helpers.
if(DEFINED PYTHON)
  run("import the installed Python package" ${CMAKE_COMMAND} -E env PYTHONPATH=${PREFIX}/${PYTHON_DIR} ${PYTHON}
      ${CMAKE_CURRENT_LIST_DIR}/check_python_package.py ${PREFIX})
  message("${last_output}")
endif()
