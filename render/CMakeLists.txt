# graspsim_render: off-screen rendering (OSMesa), camera images, reports. Depends on core only.
add_library(graspsim_render INTERFACE)
target_link_libraries(graspsim_render INTERFACE graspsim_core)
