# Render tests: the camera model, tessellation and PNG files (no GL), OSMesa rendering checked
# against analytic answers, and the images `graspsim render` writes. All carry the label "render".
file(GLOB GRASPSIM_RENDER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(test_render ${GRASPSIM_RENDER_TEST_SOURCES})
# graspsim_engines: the trial-report test simulates its grasp on a real engine when one is built.
target_link_libraries(test_render PRIVATE graspsim_render graspsim_engines GTest::gtest_main graspsim_warnings)

# Images the CLI writes are kept under the build folder for people to look at.
set(GRASPSIM_RENDER_ARTIFACTS ${CMAKE_BINARY_DIR}/artifacts)
file(MAKE_DIRECTORY ${GRASPSIM_RENDER_ARTIFACTS})
target_compile_definitions(test_render PRIVATE GRASPSIM_ASSET_DIR="${GRASPSIM_ASSET_DIR}"
  GRASPSIM_RENDER_ARTIFACT_DIR="${GRASPSIM_RENDER_ARTIFACTS}")

gtest_discover_tests(test_render TEST_FILTER "-RenderCliImage.*" TEST_LIST GRASPSIM_RENDER_TESTS
  DISCOVERY_TIMEOUT 60 PROPERTIES LABELS render)

if(TARGET graspsim)
  add_test(NAME render_cli_robot_cell
    COMMAND $<TARGET_FILE:graspsim> render ${GRASPSIM_ASSET_DIR}/scenes/robot_cell.xml --camera overhead
      --out ${GRASPSIM_RENDER_ARTIFACTS}/robot_cell_overhead.png
      --depth ${GRASPSIM_RENDER_ARTIFACTS}/robot_cell_overhead_depth.png)
  set_tests_properties(render_cli_robot_cell PROPERTIES FIXTURES_SETUP render_cli_images LABELS render)
  # The same cell as a report picture (shadows, anti-aliasing), for people; only its exit code is checked.
  add_test(NAME render_cli_robot_cell_report
    COMMAND $<TARGET_FILE:graspsim> render ${GRASPSIM_ASSET_DIR}/scenes/robot_cell.xml --camera overhead
      --preset report --out ${GRASPSIM_RENDER_ARTIFACTS}/robot_cell_overhead_report.png)
  set_tests_properties(render_cli_robot_cell_report PROPERTIES LABELS render)
  # Bad input exits with 2 (and a message), not 1 or a crash.
  add_test(NAME render_cli_unknown_camera
    COMMAND sh -c "\"$0\" render \"$1\" --camera nope --out \"$2\"; test $? -eq 2"
      $<TARGET_FILE:graspsim> ${GRASPSIM_ASSET_DIR}/scenes/robot_cell.xml ${GRASPSIM_RENDER_ARTIFACTS}/unused.png)
  set_tests_properties(render_cli_unknown_camera PROPERTIES LABELS render)
  gtest_discover_tests(test_render TEST_FILTER "RenderCliImage.*" TEST_LIST GRASPSIM_RENDER_CLI_TESTS
    DISCOVERY_TIMEOUT 60 PROPERTIES FIXTURES_REQUIRED render_cli_images LABELS render)
endif()
