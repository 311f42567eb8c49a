cmake_minimum_required(VERSION 3.24)  # 3.24: $<LINK_LIBRARY:WHOLE_ARCHIVE> (core/CMakeLists.txt, engines)
project(graspsim VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: simulations are long and the tests measure physics, not a debugger's speed.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # also lets the static libraries go into the Python module
include(GNUInstallDirs)  # install layout (cmake/install.cmake)

# ccache, where installed, makes rebuilds of unchanged sources (a second checkout, CI re-runs) cheap.
find_program(GRASPSIM_CCACHE ccache)
if(GRASPSIM_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${GRASPSIM_CCACHE})
  set(CMAKE_C_COMPILER_LAUNCHER ${GRASPSIM_CCACHE})
endif()

# Sanitizer and fuzzing builds (GRASPSIM_SANITIZE, GRASPSIM_FUZZ): before any target is defined.
include(cmake/sanitizers.cmake)
# -O1 for the code that drives the libraries (app/, tests/, python/): graspsim_driver_optimization().
include(cmake/driver_optimization.cmake)

# Warnings apply to our targets only (graspsim_warnings), never to system headers.
add_library(graspsim_warnings INTERFACE)
target_compile_options(graspsim_warnings INTERFACE -Wall -Wextra)

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(pugixml REQUIRED)
find_package(yaml-cpp REQUIRED)  # YAML campaign and search files (core/io/config_file.cc)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fcl REQUIRED)
find_package(assimp REQUIRED)
# Before CGAL: its CMake files declare BUILD_TESTING OFF, which would turn the test tree off.
include(CTest)
enable_testing()
# Mesh repair in the mesh import helper only (core/io/mesh_importer/mesh_repair.cc); header-only.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL REQUIRED)
find_package(GTest REQUIRED)

# Where the bundled assets live, for the executable's defaults and for the tests.
set(GRASPSIM_ASSET_DIR "${CMAKE_CURRENT_SOURCE_DIR}/assets")

add_subdirectory(core)
add_subdirectory(render)
add_subdirectory(grasp)
add_subdirectory(viewer)
add_subdirectory(app)
# The Python module (docs/python.md): on top of the libraries, like app/.
# Not in sanitizer or fuzzing builds: a sanitized extension cannot load into an uninstrumented python3.
option(GRASPSIM_WITH_PYTHON "Build the graspsim Python module (pybind11) into build/python" ON)
set(GRASPSIM_BUILD_PYTHON ${GRASPSIM_WITH_PYTHON})
if(GRASPSIM_SANITIZE OR GRASPSIM_FUZZ)
  set(GRASPSIM_BUILD_PYTHON OFF)
  message(STATUS "Python module: off in sanitizer and fuzzing builds")
endif()
if(GRASPSIM_BUILD_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(assets)
add_subdirectory(bench)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

# `cmake --install`: headers, libraries, executables, assets, graspsimConfig.cmake (docs/cmake-package.md).
include(cmake/install.cmake)
