# graspsim_grasp: vision, approach planning, grasp control, grasp quality, support poses, trials and
# campaigns, typed results and their report pictures. Depends on render and core only (never on
# viewer/). Qhull stays PRIVATE: only grasp/quality/convex_hull.cc includes it, the public headers
# are plain C++ and Eigen.
find_package(Qhull REQUIRED CONFIG)
include(${PROJECT_SOURCE_DIR}/cmake/opencv_parts.cmake)  # vision/: segmentation of the camera image
# report/ draws with render/gui's Dear ImGui toolkit; private like Qhull: report/'s public headers
# (trial_report.h, campaign_summary.h) are plain C++.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

file(GLOB_RECURSE GRASPSIM_GRASP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER GRASPSIM_GRASP_SOURCES EXCLUDE REGEX "/campaign/trial_worker/")
add_library(graspsim_grasp STATIC ${GRASPSIM_GRASP_SOURCES})
# Trials and campaigns create engines by name, so every program on top of grasp gets all built
# engines (graspsim_engines, core/CMakeLists.txt).
target_link_libraries(graspsim_grasp
  PUBLIC graspsim_render graspsim_core graspsim_engines
  PRIVATE graspsim_warnings Qhull::qhull_r PkgConfig::IMGUI opencv_core opencv_imgproc)

# graspsim_trial_worker: a campaign's worker process, trial after trial (campaign/trial_worker.h). Built beside the
# graspsim executable (bin/), where campaigns look first; other programs (tests, benchmarks) find
# it at the path compiled into campaign/trial_worker.cc. Every program that runs campaigns
# depends on it (app/, bench/, tests/): it links grasp, so grasp itself cannot.
add_executable(graspsim_trial_worker ${CMAKE_CURRENT_SOURCE_DIR}/campaign/trial_worker/main.cc)
set_target_properties(graspsim_trial_worker PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_include_directories(graspsim_trial_worker PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(graspsim_trial_worker PRIVATE graspsim_grasp graspsim_warnings)
set_property(SOURCE campaign/trial_worker.cc APPEND PROPERTY COMPILE_DEFINITIONS
             GRASPSIM_TRIAL_WORKER="$<TARGET_FILE:graspsim_trial_worker>")
