# The Python module `graspsim` (docs/python.md): a pybind11 extension `graspsim._graspsim` on top of
# graspsim_grasp (python/ sits on top of the libraries like app/: nothing includes it), and the
# pure-Python package around it (python/graspsim/). Built into build/python, so
# `PYTHONPATH=build/python python3 -c 'import graspsim'` works from a build tree, and installed by
# `cmake --install` under GRASPSIM_PYTHON_INSTALL_DIR.
# Debian's python3-numpy, python3-pytest and pybind11-dev are built for /usr/bin/python3; prefer
# it to whatever python3 comes first on PATH (e.g. a pyenv shim without numpy).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG)
if(NOT (Python3_FOUND AND pybind11_FOUND))
  message(WARNING "Python module not built: needs Python 3 headers and pybind11 (Debian: apt-get install "
                  "pybind11-dev python3-dev python3-numpy python3-pytest); -DGRASPSIM_WITH_PYTHON=OFF silences this")
  return()
endif()

set(GRASPSIM_PYTHON_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "Where the build puts the graspsim Python package")
set(GRASPSIM_PYTHON ${Python3_EXECUTABLE} CACHE INTERNAL "The Python the module is built for (tests/python runs it)")
graspsim_driver_optimization()  # cmake/driver_optimization.cmake: the bindings at -O1
file(GLOB GRASPSIM_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
pybind11_add_module(graspsim_python MODULE ${GRASPSIM_PYTHON_SOURCES})
set_target_properties(graspsim_python PROPERTIES OUTPUT_NAME _graspsim
                      LIBRARY_OUTPUT_DIRECTORY ${GRASPSIM_PYTHON_DIR}/graspsim)
target_include_directories(graspsim_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(graspsim_python PRIVATE graspsim_grasp graspsim_warnings nlohmann_json::nlohmann_json)
# Trials import their object meshes through graspsim_mesh_import; the module must find it built.
add_dependencies(graspsim_python graspsim_mesh_import)
# The bundled assets of this build; an installed module is told where the installed ones are
# (python/graspsim/__init__.py reads GRASPSIM_ASSETS, then _install_paths.py).
target_compile_definitions(graspsim_python PRIVATE GRASPSIM_ASSET_DIR="${GRASPSIM_ASSET_DIR}"
                           GRASPSIM_VERSION="${PROJECT_VERSION}")

# The pure-Python files beside the extension, copied at build time (edits show up on the next build).
file(GLOB GRASPSIM_PYTHON_PACKAGE CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/graspsim/*.py)
foreach(file ${GRASPSIM_PYTHON_PACKAGE})
  get_filename_component(name ${file} NAME)
  add_custom_command(TARGET graspsim_python POST_BUILD
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${GRASPSIM_PYTHON_DIR}/graspsim/${name})
endforeach()

set(GRASPSIM_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where `cmake --install` puts the graspsim Python package, relative to the prefix (Debian's layout)")
install(TARGETS graspsim_python LIBRARY DESTINATION ${GRASPSIM_PYTHON_INSTALL_DIR}/graspsim COMPONENT python)
install(FILES ${GRASPSIM_PYTHON_PACKAGE} DESTINATION ${GRASPSIM_PYTHON_INSTALL_DIR}/graspsim COMPONENT python)
# The installed package finds the installed assets (share/graspsim/assets) and helper executables
# (bin/: the mesh importer runs as a child process) relative to itself.
set(_graspsim_package_dir ${CMAKE_INSTALL_PREFIX}/${GRASPSIM_PYTHON_INSTALL_DIR}/graspsim)
file(RELATIVE_PATH GRASPSIM_PYTHON_TO_ASSETS ${_graspsim_package_dir} ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/graspsim/assets)
file(RELATIVE_PATH GRASPSIM_PYTHON_TO_BIN ${_graspsim_package_dir} ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR})
install(CODE "file(WRITE \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${GRASPSIM_PYTHON_INSTALL_DIR}/graspsim/_install_paths.py\"
  \"# Written by cmake --install: where the installed assets and executables are, relative to this package.\\nASSETS = '${GRASPSIM_PYTHON_TO_ASSETS}'\\nBIN = '${GRASPSIM_PYTHON_TO_BIN}'\\n\")"
  COMPONENT python)
