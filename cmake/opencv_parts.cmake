# OpenCV's core and imgproc, the only modules graspsim uses (grasp/vision/: segmentation; grasp/report:
# drawing), found one by one: imported targets opencv_core and opencv_imgproc (the names OpenCV's own
# package gives them) over Debian's libopencv-{core,imgproc}-dev. Not imgcodecs: PNG files go through
# libpng (render/png_codec.h), since imgcodecs loads ~140 more shared libraries into every process. find_package(OpenCV) is not used: Debian ships
# OpenCVConfig.cmake only in libopencv-dev, which depends on every OpenCV module (VTK, Qt, GDAL, ...,
# about 170 more packages on a fresh machine; docs/cluster.md, "A lean install").
include_guard(GLOBAL)

find_path(GRASPSIM_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED
          DOC "OpenCV 4 headers (Debian: libopencv-core-dev)")
foreach(part core imgproc)
  find_library(GRASPSIM_OPENCV_${part}_LIBRARY opencv_${part} REQUIRED DOC "OpenCV ${part} (Debian: libopencv-${part}-dev)")
  if(NOT EXISTS "${GRASPSIM_OPENCV_INCLUDE_DIR}/opencv2/${part}.hpp")
    message(FATAL_ERROR "OpenCV ${part}: ${GRASPSIM_OPENCV_INCLUDE_DIR}/opencv2/${part}.hpp is missing "
                        "(Debian: apt-get install libopencv-${part}-dev)")
  endif()
  if(NOT TARGET opencv_${part})
    # GLOBAL: render/ and grasp/ both link them. An imported target's include directory is a system
    # one for its users, so OpenCV's warnings are not ours.
    add_library(opencv_${part} UNKNOWN IMPORTED GLOBAL)
    set_target_properties(opencv_${part} PROPERTIES IMPORTED_LOCATION "${GRASPSIM_OPENCV_${part}_LIBRARY}"
                          INTERFACE_INCLUDE_DIRECTORIES "${GRASPSIM_OPENCV_INCLUDE_DIR}")
  endif()
endforeach()
# imgproc is built on core (its shared library links it itself).
set_property(TARGET opencv_imgproc APPEND PROPERTY INTERFACE_LINK_LIBRARIES opencv_core)
message(STATUS "OpenCV parts: ${GRASPSIM_OPENCV_core_LIBRARY}, ${GRASPSIM_OPENCV_imgproc_LIBRARY}")
