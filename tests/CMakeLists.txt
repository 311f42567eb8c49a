include(GoogleTest)
graspsim_driver_optimization()  # cmake/driver_optimization.cmake: -O1 for every test program
# The engines this build has (core/CMakeLists.txt), for tests that name one.
get_target_property(GRASPSIM_BUILT_ENGINES graspsim_engines GRASPSIM_ENGINE_NAMES)
if(NOT GRASPSIM_BUILT_ENGINES)
  set(GRASPSIM_BUILT_ENGINES "")
  message(STATUS "No physics engine built: only the core, assets and render tests are registered")
endif()
# Each test folder mirrors a module folder; every executable links the module it tests. Trials,
# campaigns and the viewer need an engine, so grasp/, viewer/, integration/ and web/ need one too.
foreach(sub core assets render grasp viewer integration results layering web fuzz python install)
  if(NOT GRASPSIM_BUILT_ENGINES AND NOT sub MATCHES "^(core|assets|render|layering|fuzz)$")
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
