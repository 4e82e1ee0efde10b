# OpenCV's core, imgproc and calib3d (all the code uses) from either Debian package set:
#  - libopencv-dev (scripts/setup.sh, the tests): OpenCV's own CMake config;
#  - `scripts/setup.sh --main` (scripts/launch.sh on a fresh machine): libopencv-core-dev,
#    libopencv-imgproc-dev and calib3d's run-time library libopencv-calib3d406 only. There is
#    no OpenCV config then, and no calib3d header: libopencv-dev and libopencv-calib3d-dev
#    both pull features2d-dev -> highgui-dev (Qt, GTK, VTK, ffmpeg ...), 170 instead of 451
#    packages for the main job (docs/benchmarks/build.md). The two calib3d functions the
#    code calls are then declared by robot_agent/perception/calib3d.hpp.
# Either way: the imported targets opencv_core, opencv_imgproc, opencv_calib3d (the names of
# OpenCV's config) and OpenCV_INCLUDE_DIRS. TCF_OPENCV_MODULES_ONLY=ON takes the second path
# even where libopencv-dev is installed (to check it on a development machine).
# Included, not a function: its variables are the caller's, hence the tcf_opencv_ prefix.
option(TCF_OPENCV_MODULES_ONLY "find OpenCV as with scripts/setup.sh --main" OFF)
if(NOT TCF_OPENCV_MODULES_ONLY)
  find_package(OpenCV QUIET CONFIG COMPONENTS core imgproc calib3d)
  if(OpenCV_FOUND)
    return()
  endif()
endif()

find_path(TCF_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4)
find_path(TCF_OPENCV_IMGPROC_INCLUDE_DIR opencv2/imgproc.hpp PATH_SUFFIXES opencv4)
if(NOT TCF_OPENCV_INCLUDE_DIR OR NOT TCF_OPENCV_IMGPROC_INCLUDE_DIR)
  message(FATAL_ERROR "OpenCV headers not found (opencv4/opencv2/core.hpp, imgproc.hpp): "
                      "run scripts/setup.sh --main (libopencv-core-dev, libopencv-imgproc-dev)")
endif()
# Debian's library version is <major><minor, 2 digits>: libopencv_core.so.406 for OpenCV 4.6.
file(STRINGS ${TCF_OPENCV_INCLUDE_DIR}/opencv2/core/version.hpp tcf_opencv_version_lines
     REGEX "#define CV_VERSION_(MAJOR|MINOR) ")
string(REGEX REPLACE ".*MAJOR +([0-9]+).*" "\\1" tcf_opencv_major "${tcf_opencv_version_lines}")
string(REGEX REPLACE ".*MINOR +([0-9]+).*" "\\1" tcf_opencv_minor "${tcf_opencv_version_lines}")
set(tcf_opencv_soversion ${tcf_opencv_major}${tcf_opencv_minor})
if(tcf_opencv_minor LESS 10)
  set(tcf_opencv_soversion ${tcf_opencv_major}0${tcf_opencv_minor})
endif()
set(OpenCV_INCLUDE_DIRS ${TCF_OPENCV_INCLUDE_DIR})
set(tcf_opencv_dependencies "")
foreach(tcf_opencv_module core imgproc calib3d)
  # The -dev package's libopencv_<module>.so, else the run-time package's versioned file.
  find_library(TCF_OPENCV_${tcf_opencv_module}_LIBRARY
               NAMES opencv_${tcf_opencv_module}
                     libopencv_${tcf_opencv_module}.so.${tcf_opencv_soversion})
  if(NOT TCF_OPENCV_${tcf_opencv_module}_LIBRARY)
    message(FATAL_ERROR "libopencv_${tcf_opencv_module} not found: run scripts/setup.sh --main")
  endif()
  add_library(opencv_${tcf_opencv_module} UNKNOWN IMPORTED)
  set_target_properties(opencv_${tcf_opencv_module} PROPERTIES
                        IMPORTED_LOCATION ${TCF_OPENCV_${tcf_opencv_module}_LIBRARY}
                        INTERFACE_INCLUDE_DIRECTORIES ${TCF_OPENCV_INCLUDE_DIR}
                        INTERFACE_LINK_LIBRARIES "${tcf_opencv_dependencies}")
  list(APPEND tcf_opencv_dependencies opencv_${tcf_opencv_module})
endforeach()
find_path(TCF_OPENCV_CALIB3D_INCLUDE_DIR opencv2/calib3d.hpp PATH_SUFFIXES opencv4)
if(NOT TCF_OPENCV_CALIB3D_INCLUDE_DIR OR TCF_OPENCV_MODULES_ONLY)
  set_property(TARGET opencv_calib3d
               PROPERTY INTERFACE_COMPILE_DEFINITIONS TCF_OPENCV_CALIB3D_DECLARATIONS)
endif()
message(STATUS "OpenCV ${tcf_opencv_major}.${tcf_opencv_minor} without its CMake config: "
               "${TCF_OPENCV_core_LIBRARY} "
               "${TCF_OPENCV_imgproc_LIBRARY} ${TCF_OPENCV_calib3d_LIBRARY}")
