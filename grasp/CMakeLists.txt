# graspsim_grasp: vision, approach planning, grasp control, grasp quality, support poses, trials and
# campaigns, typed results and their report pictures. Depends on render and core only (never on
# viewer/). Qhull stays PRIVATE: only grasp/quality/convex_hull.cc includes it, the public headers
# are plain C++ and Eigen.
find_package(Qhull REQUIRED CONFIG)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)  # vision/: segmentation of the camera image
# report/ draws with render/gui's Dear ImGui toolkit; private like Qhull: report/'s public headers
# (trial_report.h, campaign_summary.h) are plain C++.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

file(GLOB_RECURSE GRASPSIM_GRASP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(graspsim_grasp STATIC ${GRASPSIM_GRASP_SOURCES})
# Trials and campaigns create engines by name, so every program on top of grasp gets all built
# engines (graspsim_engines, core/CMakeLists.txt).
target_link_libraries(graspsim_grasp
  PUBLIC graspsim_render graspsim_core graspsim_engines
  PRIVATE graspsim_warnings Qhull::qhull_r PkgConfig::IMGUI opencv_core opencv_imgproc)
target_include_directories(graspsim_grasp SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
