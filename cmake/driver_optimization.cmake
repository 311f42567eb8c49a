# How hard the compiler optimizes each part (docs/testing.md, "Build time"). The libraries
# (core, render, grasp, viewer, the engines, the mesh import helper) and the benchmarks keep the
# build type's -O3: they are what runs, and what the benchmarks measure. The code that only drives
# them (the CLI's commands, the tests, the Python bindings) spends its time in the libraries, so
# it is compiled at -O1: about a quarter less compile time for those files, which are half of a
# cold build's compile time (their time is code generation: CLI11's inline code alone is 8.8 s of
# every CLI file at -O3). pybind11 still links the bindings with LTO. -O1 and -O3 give the same
# IEEE results on x86-64 (no fast-math, no FMA contraction without -march), so trial results do
# not depend on it. Sanitizer and fuzzing builds choose their own level (cmake/sanitizers.cmake).
macro(graspsim_driver_optimization)
  if(CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT GRASPSIM_SANITIZE AND NOT GRASPSIM_FUZZ)
    add_compile_options(-O1)
  endif()
endmacro()
