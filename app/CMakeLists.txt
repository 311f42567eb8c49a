graspsim_driver_optimization()  # cmake/driver_optimization.cmake

# The graspsim executable (the CLI): one subcommand per file, on top of every library; the top of
# the layering (core <- render <- grasp <- viewer <- app).
file(GLOB GRASPSIM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(graspsim ${GRASPSIM_CLI_SOURCES})
set_target_properties(graspsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
add_dependencies(graspsim graspsim_trial_worker)  # campaigns run their trials in it
target_link_libraries(graspsim PRIVATE graspsim_viewer graspsim_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(graspsim PRIVATE GRASPSIM_ASSET_DIR="${GRASPSIM_ASSET_DIR}"
  GRASPSIM_VERSION="${PROJECT_VERSION}")

# `make regenerate_support_modes` rewrites assets/objects/NAME.support.json after an object or the
# support-mode computation changed (docs/support-poses.md); tests/grasp/support checks they are current.
add_custom_target(regenerate_support_modes
  COMMAND graspsim support --write
  DEPENDS graspsim
  COMMENT "Recomputing assets/objects/*.support.json")
