# graspsim_viewer: embedded HTTP server for the browser viewer. Depends on grasp, render, core.
add_library(graspsim_viewer INTERFACE)
target_link_libraries(graspsim_viewer INTERFACE graspsim_grasp)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
