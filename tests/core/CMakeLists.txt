# Core tests: one executable per sub-module, discovered by CTest.
function(graspsim_core_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE graspsim_core graspsim_engines graspsim_warnings GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE GRASPSIM_ASSET_DIR="${GRASPSIM_ASSET_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB GRASPSIM_CORE_TEST_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${GRASPSIM_CORE_TEST_DIRS})
  if(IS_DIRECTORY ${dir})
    get_filename_component(sub ${dir} NAME)
    file(GLOB srcs CONFIGURE_DEPENDS ${dir}/*.cc)
    if(srcs)
      graspsim_core_test(test_core_${sub} ${srcs})
    endif()
  endif()
endforeach()

# test_core_physics checks that exactly the engines built here registered themselves: an engine whose
# registrar the linker dropped would otherwise show up only as skipped tests.
if(TARGET test_core_physics)
  target_compile_definitions(test_core_physics PRIVATE
    GRASPSIM_BUILT_ENGINES="$<JOIN:$<TARGET_PROPERTY:graspsim_engines,GRASPSIM_ENGINE_NAMES>,$<COMMA>>")
endif()

# The Bullet backend's own tests (physics/test_bullet_mesh_pairs.cc) use its private factory and
# geometry when it is built.
if(TARGET test_core_physics AND TARGET graspsim_engine_bullet)
  target_compile_definitions(test_core_physics PRIVATE GRASPSIM_TEST_BULLET_FILES)
endif()

# The MJCF export round trip (physics/test_mjcf_export.cc) reads the exported file with plain MuJoCo
# when the mujoco backend is built (its library brings MuJoCo's).
if(TARGET test_core_physics AND TARGET graspsim_engine_mujoco)
  target_compile_definitions(test_core_physics PRIVATE GRASPSIM_TEST_MUJOCO_FILES)
endif()
