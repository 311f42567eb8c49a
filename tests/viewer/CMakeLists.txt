# The viewer's HTTP server against a real trial directory, through a real HTTP client.
pkg_check_modules(HTTPLIB_TEST REQUIRED IMPORTED_TARGET cpp-httplib)
file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(test_viewer ${srcs})
target_link_libraries(test_viewer PRIVATE graspsim_viewer GTest::gtest_main graspsim_warnings PkgConfig::HTTPLIB_TEST)
add_dependencies(test_viewer graspsim_trial_worker)  # its campaign test runs trials in it
target_compile_definitions(test_viewer PRIVATE GRASPSIM_ASSET_DIR="${GRASPSIM_ASSET_DIR}")
gtest_discover_tests(test_viewer DISCOVERY_TIMEOUT 60 PROPERTIES LABELS viewer TIMEOUT 120)

if(TARGET graspsim)
  set(EXPECT ${PROJECT_SOURCE_DIR}/tests/integration/expect.sh)
  add_test(NAME cli.serve_missing_dir COMMAND ${EXPECT} 2 "not a directory" -- $<TARGET_FILE:graspsim> serve /nonexistent/dir)
  add_test(NAME cli.serve_not_results COMMAND ${EXPECT} 2 "neither a campaign directory" -- $<TARGET_FILE:graspsim> serve ${PROJECT_SOURCE_DIR}/docs)
  add_test(NAME cli.live_help COMMAND ${EXPECT} 0 "token in the printed URL" -- $<TARGET_FILE:graspsim> live --help)
  add_test(NAME cli.live_no_object COMMAND ${EXPECT} 2 "give a SCENE file, --object NAME or --mesh FILE" -- $<TARGET_FILE:graspsim> live --port 0)
  add_test(NAME cli.serve_bad_port COMMAND ${EXPECT} 2 "port" -- $<TARGET_FILE:graspsim> serve ${PROJECT_SOURCE_DIR}/docs --port 70000)
endif()
