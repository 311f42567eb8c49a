# Tests of the generated assets: the object database generator and its committed output.
include(GoogleTest)

add_executable(test_assets test_object_generator.cc test_object_scenes.cc)
target_link_libraries(test_assets PRIVATE
  graspsim_objectgen graspsim_core GTest::gtest_main nlohmann_json::nlohmann_json pugixml::pugixml graspsim_warnings)
# The committed database the test compares a fresh run against.
target_compile_definitions(test_assets PRIVATE GRASPSIM_ASSET_DIR="${GRASPSIM_ASSET_DIR}")
gtest_discover_tests(test_assets)
