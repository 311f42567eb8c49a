# A project outside graspsim's tree, built against the installed package only (tests/install): what
# a lab's own code on top of graspsim starts with.
cmake_minimum_required(VERSION 3.24)
project(graspsim_outside_project LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(graspsim 0.1 REQUIRED)
message(STATUS "graspsim ${graspsim_VERSION}: engines ${graspsim_ENGINES}, assets ${GRASPSIM_ASSET_DIR}")

add_executable(drop_on_table drop_on_table.cc)
target_link_libraries(drop_on_table PRIVATE graspsim::grasp)
target_compile_definitions(drop_on_table PRIVATE GRASPSIM_ASSET_DIR="${GRASPSIM_ASSET_DIR}")
