# Benchmarks: standalone executables printing timings (not tests; run by hand or by `graspsim bench`).
add_executable(graspsim_bench_render render_bench.cc)
target_link_libraries(graspsim_bench_render PRIVATE graspsim_render graspsim_warnings)
target_compile_definitions(graspsim_bench_render PRIVATE GRASPSIM_ASSET_DIR="${GRASPSIM_ASSET_DIR}")
set_target_properties(graspsim_bench_render PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
