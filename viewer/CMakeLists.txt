# graspsim_viewer: the embedded HTTP server of `graspsim serve` (server/), on top of grasp, render
# and core. cpp-httplib is Debian's compiled library (libcpp-httplib.so, TLS/zlib built in; we
# serve plain HTTP on loopback).
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
file(GLOB GRASPSIM_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/server/*.cc)
add_library(graspsim_viewer STATIC ${GRASPSIM_VIEWER_SOURCES})
target_link_libraries(graspsim_viewer PUBLIC graspsim_grasp PRIVATE graspsim_warnings PkgConfig::HTTPLIB)
target_compile_definitions(graspsim_viewer PUBLIC GRASPSIM_WEB_DIR="${PROJECT_SOURCE_DIR}/web/dist")
