# graspsim_grasp: vision, approach planning, grasp control, quality, trials and campaigns.
# Depends on render and core.
add_library(graspsim_grasp INTERFACE)
target_link_libraries(graspsim_grasp INTERFACE graspsim_render)
