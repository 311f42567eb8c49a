# The object database generator: code that builds the ten bundled object meshes and their scene
# files. Its output is committed in assets/objects; tests/assets regenerates and compares bytes.
add_library(graspsim_objectgen STATIC
  number_format.cc
  object_shapes.cc
  objects.cc
  object_files.cc)
target_include_directories(graspsim_objectgen PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(graspsim_objectgen PUBLIC graspsim_core PRIVATE graspsim_warnings)

add_executable(graspsim_make_objects generate_objects_main.cc)
target_link_libraries(graspsim_make_objects PRIVATE graspsim_objectgen graspsim_warnings)

# `make regenerate_objects` rewrites the committed database after a recipe change (not run by
# default: the committed files are the reference the test compares against).
add_custom_target(regenerate_objects
  COMMAND graspsim_make_objects ${CMAKE_CURRENT_SOURCE_DIR}/../objects
  COMMENT "Regenerating assets/objects")
