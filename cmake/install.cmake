# `cmake --install build --prefix P` (docs/cmake-package.md): the libraries graspsim_core,
# graspsim_render, graspsim_grasp and the built engines as graspsim:: targets, their headers under
# include/graspsim/, the executables (graspsim and its helpers) in bin/, the bundled assets in
# share/graspsim/assets/, and graspsimConfig.cmake with its version file in
# lib/cmake/graspsim/, so another project can `find_package(graspsim)`.
include(CMakePackageConfigHelpers)

set(GRASPSIM_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/graspsim)
set(GRASPSIM_INSTALL_ASSETDIR ${CMAKE_INSTALL_DATADIR}/graspsim/assets)

# The libraries are static: their PRIVATE dependencies (graspsim_warnings, the engines' own
# libraries, OpenCV, Qhull...) are part of their link interface, so each is exported or recreated by
# the config file.
get_target_property(_graspsim_engines graspsim_engines GRASPSIM_ENGINE_NAMES)
if(NOT _graspsim_engines)
  set(_graspsim_engines "")
endif()
set(_graspsim_exported graspsim_warnings graspsim_core graspsim_render graspsim_grasp graspsim_engines)
foreach(engine ${_graspsim_engines})
  list(APPEND _graspsim_exported graspsim_engine_${engine})
endforeach()
foreach(target ${_graspsim_exported})
  string(REGEX REPLACE "^graspsim_" "" export_name ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
endforeach()
install(TARGETS ${_graspsim_exported} EXPORT graspsimTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
install(EXPORT graspsimTargets NAMESPACE graspsim:: DESTINATION ${GRASPSIM_INSTALL_CMAKEDIR} COMPONENT development)

# Headers keep their source paths ("core/scene/model.h"), under include/graspsim/.
foreach(dir core render grasp)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/graspsim
          COMPONENT development FILES_MATCHING PATTERN "*.h")
endforeach()

# The executables and the helpers they (and the libraries) start as child processes.
install(TARGETS graspsim graspsim_mesh_import graspsim_trial_worker RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        COMPONENT runtime)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/ DESTINATION ${GRASPSIM_INSTALL_ASSETDIR} COMPONENT runtime
        PATTERN CMakeLists.txt EXCLUDE PATTERN generator EXCLUDE)

# How the config file recreates each built engine's imported target.
set(GRASPSIM_CONFIG_ENGINE_TARGETS "")
foreach(engine ${_graspsim_engines})
  string(TOUPPER ${engine} upper)
  get_target_property(module graspsim_engines GRASPSIM_ENGINE_PKG_${engine})
  get_target_property(files graspsim_engines GRASPSIM_ENGINE_FILES_${engine})
  if(module)
    string(APPEND GRASPSIM_CONFIG_ENGINE_TARGETS "_graspsim_pkg_target(GRASPSIM_${upper} ${module})\n")
  else()
    list(GET files 0 library)
    list(GET files 1 include_dir)
    string(APPEND GRASPSIM_CONFIG_ENGINE_TARGETS "_graspsim_file_target(GRASPSIM_${upper}::engine \"${library}\" \"${include_dir}\")\n")
  endif()
endforeach()
set(GRASPSIM_CONFIG_ENGINES "${_graspsim_engines}")

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/graspsimConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/cmake/graspsimConfig.cmake
                              INSTALL_DESTINATION ${GRASPSIM_INSTALL_CMAKEDIR}
                              PATH_VARS GRASPSIM_INSTALL_ASSETDIR CMAKE_INSTALL_BINDIR)
# 0.x: a minor version may break the API, so only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/graspsimConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/graspsimConfig.cmake ${PROJECT_BINARY_DIR}/cmake/graspsimConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/opencv_parts.cmake
        DESTINATION ${GRASPSIM_INSTALL_CMAKEDIR} COMPONENT development)
