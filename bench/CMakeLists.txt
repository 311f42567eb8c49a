# Benchmarks: standalone executables printing timings (not tests; run by hand or by `graspsim bench`).
add_executable(graspsim_bench_render render_bench.cc)
target_link_libraries(graspsim_bench_render PRIVATE graspsim_render graspsim_warnings)
target_compile_definitions(graspsim_bench_render PRIVATE GRASPSIM_ASSET_DIR="${GRASPSIM_ASSET_DIR}")
set_target_properties(graspsim_bench_render PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# The benchmark suite (docs/performance.md). Its raw-engine baselines live in core/physics/<engine>/
# (core/physics/raw_boxes.h), the only folders that include engine headers.
add_executable(graspsim_bench bench_main.cc bench_engine.cc bench_collision.cc bench_tactile.cc bench_trial.cc)
target_link_libraries(graspsim_bench PRIVATE graspsim_grasp graspsim_warnings)
target_include_directories(graspsim_bench PRIVATE ${PROJECT_SOURCE_DIR})
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bench_build_type)
target_compile_definitions(graspsim_bench PRIVATE GRASPSIM_ASSET_DIR="${GRASPSIM_ASSET_DIR}"
                           GRASPSIM_BENCH_FLAGS="${CMAKE_BUILD_TYPE}: ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bench_build_type}}")
set_target_properties(graspsim_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
