# graspsim_core: scene model, loaders, kinematics, collision, physics interface and sensors.
# Depends on nothing else of ours. Sources are picked up per sub-folder; engine backends
# (physics/bullet, physics/ode) are added by their own CMakeLists so their headers stay private.
file(GLOB GRASPSIM_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/common/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/kinematics/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/collision/*.cc)

add_library(graspsim_core STATIC ${GRASPSIM_CORE_SOURCES})
target_include_directories(graspsim_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(graspsim_core
  PUBLIC Eigen3::Eigen
  PRIVATE graspsim_warnings pugixml::pugixml assimp::assimp fcl nlohmann_json::nlohmann_json)
