# graspsim_render: off-screen rendering (OSMesa), camera images, image files, and the Dear ImGui
# drawing toolkit for report pictures (gui/). Depends on core only (never on grasp/ or viewer/).
# OSMesa, GL and libpng stay PRIVATE: the public headers outside gui/ are plain C++ and Eigen, so
# users of rendered images need neither GL nor libpng headers.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)  # PNG files (png_codec.cc); Debian: libpng-dev

# Dear ImGui draws the pictures of gui/. Private: gui/'s ImGui headers (imgui_offscreen.h,
# gui_widgets.h, plot.h) are for .cc files of libraries that link Dear ImGui privately themselves.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

file(GLOB GRASPSIM_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cc)
add_library(graspsim_render STATIC ${GRASPSIM_RENDER_SOURCES})
target_link_libraries(graspsim_render
  PUBLIC graspsim_core
  PRIVATE graspsim_warnings PkgConfig::OSMESA PkgConfig::IMGUI PNG::PNG)
