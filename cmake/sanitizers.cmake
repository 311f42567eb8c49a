# Sanitized and fuzzing builds (docs/testing.md, "Sanitizers and fuzzing"). Each is a build
# directory of its own, configured by scripts/sanitize.sh or scripts/fuzz.sh; every target of the
# project, the mesh import helper included, is then compiled and linked with the sanitizer.
#
# GRASPSIM_SANITIZE: "address,undefined" (ASan + UBSan, the first report ends the program: no
# recovery, so a test cannot pass over one) or "thread" (TSan, for the campaign workers and the
# viewer server's threads). Empty: an ordinary build.
set(GRASPSIM_SANITIZE "" CACHE STRING "Sanitizers for every target: address,undefined | thread | empty")
# GRASPSIM_FUZZ: clang only; libFuzzer targets (tests/fuzz/) with ASan + UBSan on all code. Without
# it the same targets are small programs that run their corpus once, as ordinary tests.
option(GRASPSIM_FUZZ "Build the libFuzzer targets of tests/fuzz (clang, ASan + UBSan)" OFF)

set(_graspsim_sanitizers "${GRASPSIM_SANITIZE}")
if(GRASPSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GRASPSIM_FUZZ needs clang (libFuzzer): configure with CXX=clang++ CC=clang")
  endif()
  set(_graspsim_sanitizers "address,undefined")
  # Instrument everything for coverage; only the fuzz targets link libFuzzer's main (tests/fuzz).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(_graspsim_sanitizers)
  if(NOT _graspsim_sanitizers MATCHES "^(address,undefined|undefined,address|address|undefined|thread)$")
    message(FATAL_ERROR "GRASPSIM_SANITIZE: '${_graspsim_sanitizers}' is none of address,undefined | thread")
  endif()
  # Frame pointers and line tables make the reports readable. Line tables only (-g1): a report's
  # stack names file and line all the same, and full debug information of the CGAL mesh repair
  # alone took 157 s instead of 99 s to compile (and 3 GB instead of 2.5 GB) on one core.
  add_compile_options(-fsanitize=${_graspsim_sanitizers} -fno-omit-frame-pointer -g1)
  if(GRASPSIM_SANITIZE AND NOT GRASPSIM_FUZZ)
    # -O1 after the build type's -O3: what the sanitizers' authors advise, and with ASan's
    # instrumentation -O3 takes several times as long to compile (minutes for one file on CI's
    # two cores) for tests that run only a little faster. NDEBUG stays, as in Release.
    # GRASPSIM_SANITIZE_OPT=0 (scripts/sanitize.sh ci): -O0 compiles a file in about 40 % of the
    # time, for the CI subset whose tests are readers of small inputs; the mesh import helper keeps
    # -O1 there (core/CMakeLists.txt): its CGAL repair is what those tests spend their time in.
    set(GRASPSIM_SANITIZE_OPT 1 CACHE STRING "Optimization level (0 or 1) of a sanitizer build")
    if(NOT GRASPSIM_SANITIZE_OPT MATCHES "^[01]$")
      message(FATAL_ERROR "GRASPSIM_SANITIZE_OPT: '${GRASPSIM_SANITIZE_OPT}' is neither 0 nor 1")
    endif()
    add_compile_options(-O${GRASPSIM_SANITIZE_OPT})
  endif()
  add_link_options(-fsanitize=${_graspsim_sanitizers})
  if(NOT _graspsim_sanitizers STREQUAL "thread")
    add_compile_options(-fno-sanitize-recover=all)
  endif()
  message(STATUS "Sanitizers: ${_graspsim_sanitizers}")
endif()
