include(GoogleTest)
# Each test folder mirrors a module folder; every executable links the module it tests.
foreach(sub core assets render grasp viewer integration results layering web)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
