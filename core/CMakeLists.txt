# graspsim_core: scene model, loaders, kinematics, collision, physics interface and sensors.
# Depends on nothing else of ours. Sources are picked up per sub-folder; engine backends
# (physics/bullet, physics/ode) are added by their own CMakeLists so their headers stay private.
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
target_include_directories(graspsim_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(graspsim_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE graspsim_warnings pugixml::pugixml assimp::assimp fcl yaml-cpp)

# Physics backends. Their sources are part of graspsim_core, but only they include engine headers;
# the engine libraries are linked privately. Bullet is Debian's double-precision build.
pkg_check_modules(BULLET64 REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
file(GLOB GRASPSIM_BULLET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/physics/bullet/*.cc)
file(GLOB GRASPSIM_ODE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/physics/ode/*.cc)
if(GRASPSIM_BULLET_SOURCES)
  target_sources(graspsim_core PRIVATE ${GRASPSIM_BULLET_SOURCES})
  target_link_libraries(graspsim_core PRIVATE PkgConfig::BULLET64)
  target_compile_definitions(graspsim_core PRIVATE GRASPSIM_HAVE_BULLET BT_USE_DOUBLE_PRECISION)
endif()
if(GRASPSIM_ODE_SOURCES)
  target_sources(graspsim_core PRIVATE ${GRASPSIM_ODE_SOURCES})
  target_link_libraries(graspsim_core PRIVATE PkgConfig::ODE)
  target_compile_definitions(graspsim_core PRIVATE GRASPSIM_HAVE_ODE)
endif()
