# Benchmarks: standalone executables printing timings (not tests; run by hand or by `graspsim bench`).
add_executable(graspsim_bench_render render_bench.cc)
target_link_libraries(graspsim_bench_render PRIVATE graspsim_render graspsim_warnings)
target_compile_definitions(graspsim_bench_render PRIVATE GRASPSIM_ASSET_DIR="${GRASPSIM_ASSET_DIR}")
set_target_properties(graspsim_bench_render PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# The benchmark suite (docs/performance.md) compares graspsim's engines with raw-engine baselines
# (baselines/: plain Bullet and ODE code behind the engine-free raw_boxes.h and raw_hand.h), so it
# needs both engines; the baselines use the engines' libraries directly, not graspsim's backends.
if(NOT (TARGET graspsim_engine_bullet AND TARGET graspsim_engine_ode))
  message(STATUS "graspsim_bench not built: it needs both the Bullet and the ODE engine")
  return()
endif()
file(GLOB GRASPSIM_BENCH_BASELINES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/baselines/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/baselines/bullet/*.cc ${CMAKE_CURRENT_SOURCE_DIR}/baselines/ode/*.cc)
add_executable(graspsim_bench bench_main.cc bench_engine.cc bench_hand.cc mujoco_reference.cc bench_collision.cc
                              bench_tactile.cc bench_trial.cc bench_search.cc bench_campaign.cc bench_lift.cc bench_contacts.cc bench_viewer.cc ${GRASPSIM_BENCH_BASELINES})
pkg_check_modules(HTTPLIB_BENCH REQUIRED IMPORTED_TARGET cpp-httplib)  # the viewer group's client
target_link_libraries(graspsim_bench PRIVATE graspsim_viewer graspsim_warnings PkgConfig::HTTPLIB_BENCH
                      PkgConfig::GRASPSIM_BULLET PkgConfig::GRASPSIM_ODE)
target_include_directories(graspsim_bench PRIVATE ${PROJECT_SOURCE_DIR})
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bench_build_type)
target_compile_definitions(graspsim_bench PRIVATE GRASPSIM_ASSET_DIR="${GRASPSIM_ASSET_DIR}"
                           GRASPSIM_BENCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
                           GRASPSIM_BENCH_FLAGS="${CMAKE_BUILD_TYPE}: ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bench_build_type}}")
add_dependencies(graspsim_bench graspsim_trial_worker)  # the trial group runs campaigns
set_target_properties(graspsim_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# MuJoCo (Debian's libmujoco-dev) is optional: a reference row for the grasp scene when found.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)
if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
  message(STATUS "MuJoCo found: ${MUJOCO_LIBRARY} (graspsim_bench reference rows)")
  target_include_directories(graspsim_bench SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(graspsim_bench PRIVATE ${MUJOCO_LIBRARY})
  target_compile_definitions(graspsim_bench PRIVATE GRASPSIM_HAVE_MUJOCO)
else()
  message(STATUS "MuJoCo not found: graspsim_bench skips its reference rows")
endif()
