# Generated assets: the object database generator (its output is committed under objects/ and
# checked against a fresh run by tests/assets).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/generator/CMakeLists.txt)
  add_subdirectory(generator)
endif()
