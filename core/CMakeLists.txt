# graspsim_core: scene model, loaders, kinematics, collision, physics interface and sensors.
# Depends on nothing else of ours. Sources are picked up per sub-folder; the physics engines
# (physics/bullet, physics/ode, physics/mujoco) are separate libraries, below, and core builds without any.
file(GLOB GRASPSIM_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/common/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/kinematics/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/collision/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/physics/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/control/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/sensors/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cc)

add_library(graspsim_core STATIC ${GRASPSIM_CORE_SOURCES})
# Headers are included as "core/...", "grasp/...": from the source tree, or from include/graspsim/
# of an installed package (cmake/install.cmake).
target_include_directories(graspsim_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/graspsim>)
# urdfdom (Debian's liburdfdom-dev) parses URDF robots for the scene reader (io/urdf_import.cc).
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
# Qhull (as in grasp/) measures a mesh hull's volume: is it concave enough to cut (mesh/convex_decomposition.cc).
find_package(Qhull REQUIRED CONFIG)
target_link_libraries(graspsim_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE graspsim_warnings pugixml::pugixml fcl yaml-cpp PkgConfig::URDFDOM Qhull::qhull_r)

# graspsim_mesh_import: the only program that runs assimp, as a process of its own under limits
# (io/mesh_import.h says why). Built beside the graspsim executable (bin/), where importMesh looks
# first; programs elsewhere (the tests) find it at the path compiled into io/mesh_import.cc. It
# shares only the pipe format (io/mesh_wire.cc) with core, and every target linking core gets it
# built first.
file(GLOB GRASPSIM_MESH_IMPORTER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/mesh_importer/*.cc)
# Besides the pipe format it shares the mesh's plain data and topology count (mesh/tri_mesh.cc);
# CGAL (header-only, slow to compile) is compiled in its repair and hull files alone.
add_executable(graspsim_mesh_import ${GRASPSIM_MESH_IMPORTER_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/io/mesh_wire.cc
               ${CMAKE_CURRENT_SOURCE_DIR}/mesh/tri_mesh.cc)
set_target_properties(graspsim_mesh_import PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_include_directories(graspsim_mesh_import PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(graspsim_mesh_import PRIVATE graspsim_warnings assimp::assimp pugixml::pugixml CGAL::CGAL Eigen3::Eigen)
add_dependencies(graspsim_core graspsim_mesh_import)
if(GRASPSIM_SANITIZE AND NOT GRASPSIM_FUZZ)
  target_compile_options(graspsim_mesh_import PRIVATE -O1)  # even at GRASPSIM_SANITIZE_OPT=0 (cmake/sanitizers.cmake)
endif()
set_property(SOURCE io/mesh_import.cc APPEND PROPERTY COMPILE_DEFINITIONS
             GRASPSIM_MESH_IMPORTER="$<TARGET_FILE:graspsim_mesh_import>")
# The bundled assets are a directory scene files may always read from (io/scene_xml.h).
set_property(SOURCE io/allowed_dirs.cc APPEND PROPERTY COMPILE_DEFINITIONS
             GRASPSIM_ASSET_DIR="${GRASPSIM_ASSET_DIR}")

# Physics engines: one library per engine, in its own folder, linking core and the engine PRIVATE
# (engine headers never reach its users). Each registers itself with core's registry
# (physics/engine_registry.h) from a static EngineRegistrar, which nothing references by name; so
# graspsim_engines links every built engine as a WHOLE_ARCHIVE (a plain static library's unreferenced
# object would be dropped by the linker, and the engine with it). Static libraries rather than an
# OBJECT library: an object library's objects reach only the targets that link it directly, while
# graspsim_engines is linked by graspsim_grasp and must carry the engines up to every executable.
# Programs that can create an engine link graspsim_engines; it is empty when no engine is built.
option(GRASPSIM_WITH_BULLET "Build the Bullet physics engine (graspsim_engine_bullet)" ON)
option(GRASPSIM_WITH_ODE "Build the ODE physics engine (graspsim_engine_ode)" ON)
option(GRASPSIM_WITH_MUJOCO "Build the MuJoCo physics engine (graspsim_engine_mujoco)" ON)
add_library(graspsim_engines INTERFACE)

# An engine's library from the calling folder's *.cc, linking core and `link_target` PRIVATE, added
# whole to graspsim_engines (so its registrar is kept) and to the list of built engine names.
function(_graspsim_engine_library name link_target)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
  add_library(graspsim_engine_${name} STATIC ${sources})
  target_link_libraries(graspsim_engine_${name} PRIVATE graspsim_core graspsim_warnings ${link_target})
  target_compile_definitions(graspsim_engine_${name} PRIVATE ${ARGN})
  # The installed package names the engine graspsim::engine_<name> (cmake/install.cmake); export
  # does not rename targets inside $<LINK_LIBRARY>, so the installed form is spelled out.
  target_link_libraries(graspsim_engines INTERFACE "$<BUILD_INTERFACE:$<LINK_LIBRARY:WHOLE_ARCHIVE,graspsim_engine_${name}>>"
                        "$<INSTALL_INTERFACE:$<LINK_LIBRARY:WHOLE_ARCHIVE,graspsim::engine_${name}>>")
  set_property(TARGET graspsim_engines APPEND PROPERTY GRASPSIM_ENGINE_NAMES ${name})
endfunction()

# Sets <out> to whether GRASPSIM_WITH_<NAME> asks for the engine, saying so when it does not.
function(_graspsim_engine_wanted name out)
  string(TOUPPER ${name} upper)
  set(${out} ${GRASPSIM_WITH_${upper}} PARENT_SCOPE)
  if(NOT GRASPSIM_WITH_${upper})
    message(STATUS "${name} engine: off (GRASPSIM_WITH_${upper}=OFF)")
  endif()
endfunction()

# graspsim_add_engine(<name> <pkg-config module> <Debian package> [compile definitions...]), called
# from physics/<name>/: builds graspsim_engine_<name> from the folder's *.cc when GRASPSIM_WITH_<NAME>
# is on and pkg-config finds the engine; a missing engine is a warning, not an error. The engine's
# imported target PkgConfig::GRASPSIM_<NAME> is global, for the benchmark baselines (bench/).
function(graspsim_add_engine name module debian_package)
  _graspsim_engine_wanted(${name} wanted)
  if(NOT wanted)
    return()
  endif()
  string(TOUPPER ${name} upper)
  pkg_check_modules(GRASPSIM_${upper} IMPORTED_TARGET GLOBAL ${module})
  if(NOT GRASPSIM_${upper}_FOUND)
    message(WARNING "${name} engine not built: pkg-config finds no '${module}' (Debian: apt-get install "
                    "${debian_package}); configure with -DGRASPSIM_WITH_${upper}=OFF to silence this")
    return()
  endif()
  _graspsim_engine_library(${name} PkgConfig::GRASPSIM_${upper} ${ARGN})
  # The installed package's config recreates the imported target from this (cmake/install.cmake).
  set_property(TARGET graspsim_engines PROPERTY GRASPSIM_ENGINE_PKG_${name} ${module})
endfunction()

# graspsim_add_engine_by_files(<name> <header> <library> <Debian package> [compile definitions...]):
# the same for an engine without a pkg-config module (MuJoCo), found with find_path(<header>) and
# find_library(<library>); its imported target GRASPSIM_<NAME>::engine (includes SYSTEM, as for every
# imported target) is global like the others.
function(graspsim_add_engine_by_files name header library debian_package)
  _graspsim_engine_wanted(${name} wanted)
  if(NOT wanted)
    return()
  endif()
  string(TOUPPER ${name} upper)
  find_path(GRASPSIM_${upper}_INCLUDE_DIR ${header})
  find_library(GRASPSIM_${upper}_LIBRARY ${library})
  if(NOT (GRASPSIM_${upper}_INCLUDE_DIR AND GRASPSIM_${upper}_LIBRARY))
    message(WARNING "${name} engine not built: no ${header} or lib${library} found (Debian: apt-get install "
                    "${debian_package}); configure with -DGRASPSIM_WITH_${upper}=OFF to silence this")
    return()
  endif()
  message(STATUS "${name} engine: ${GRASPSIM_${upper}_LIBRARY}")
  add_library(GRASPSIM_${upper}::engine UNKNOWN IMPORTED GLOBAL)
  set_target_properties(GRASPSIM_${upper}::engine PROPERTIES IMPORTED_LOCATION ${GRASPSIM_${upper}_LIBRARY}
                        INTERFACE_INCLUDE_DIRECTORIES ${GRASPSIM_${upper}_INCLUDE_DIR})
  _graspsim_engine_library(${name} GRASPSIM_${upper}::engine ${ARGN})
  set_property(TARGET graspsim_engines PROPERTY GRASPSIM_ENGINE_FILES_${name}
               "${GRASPSIM_${upper}_LIBRARY}" "${GRASPSIM_${upper}_INCLUDE_DIR}")
endfunction()

add_subdirectory(physics/bullet)
add_subdirectory(physics/ode)
add_subdirectory(physics/mujoco)
