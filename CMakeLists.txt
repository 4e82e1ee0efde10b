cmake_minimum_required(VERSION 3.22)
project(tcf VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_compile_options(-Wall -Wextra -Wpedantic)

# Paths the code needs at run time (configs) are compiled in as defaults; every
# executable still takes them as flags.
set(TCF_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
add_compile_definitions(TCF_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
find_package(GTest REQUIRED)
find_package(CycloneDDS REQUIRED)
include(cmake/TcfOpenCV.cmake)  # OpenCV from libopencv-dev or only its modules' packages
find_package(PkgConfig REQUIRED)
pkg_check_modules(APRILTAG REQUIRED IMPORTED_TARGET apriltag)

# Adds every subfolder of the current folder that has its own CMakeLists.txt (one module
# each), so a new module needs no edit of its parent.
function(tcf_add_module_subdirectories)
  file(GLOB children RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
  list(SORT children)
  foreach(child ${children})
    get_filename_component(dir ${child} DIRECTORY)
    add_subdirectory(${dir})
  endforeach()
endfunction()

enable_testing()

# Libraries first (no DDS in them), then the DDS layer, the processes, the CLI.
# The main job's targets are unity builds (TCF_UNITY, default on): a library's sources are
# compiled a few at a time in one translation unit, so the heavy headers (Eigen, OpenCV,
# nlohmann_json, CLI11) are parsed once per batch instead of once per file; the first build
# on a fresh machine takes about half the CPU time (docs/benchmarks/build.md). Same code,
# same results; the tests and benchmarks keep one translation unit per file.
option(TCF_UNITY "unity builds for the main job's libraries and processes" ON)
set(CMAKE_UNITY_BUILD ${TCF_UNITY})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
add_subdirectory(common)
add_subdirectory(idl)
add_subdirectory(coordinator)
add_subdirectory(robot_agent)
add_subdirectory(sim)
add_subdirectory(dashboard)
add_subdirectory(tools/tcf)
set(CMAKE_UNITY_BUILD OFF)
add_subdirectory(tests)
add_subdirectory(bench)
