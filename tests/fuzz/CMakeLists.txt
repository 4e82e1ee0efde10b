# libFuzzer targets, one per reader (clang only: -fsanitize=fuzzer,address,undefined).
# In the main g++ build this file only registers the ctest test, which runs
# scripts/fuzz.sh; that script configures this folder as a project of its own with clang
# into build-fuzz/, builds the targets and runs each for a bounded time.
if(NOT CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  add_test(NAME fuzz_readers COMMAND bash ${TCF_SOURCE_DIR}/scripts/fuzz.sh 12)
  # Builds build-fuzz/ on a clean clone (~2 min on 2 cores), then 9 targets x 12 s.
  set_tests_properties(fuzz_readers PROPERTIES TIMEOUT 900 LABELS fuzz)
  return()
endif()

cmake_minimum_required(VERSION 3.22)
project(tcf_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "tests/fuzz needs clang (libFuzzer): configure with CMAKE_CXX_COMPILER=clang++")
endif()
get_filename_component(TCF_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core)  # headers only (perception types)

# Our code is instrumented for coverage and checked by ASan + UBSan; a UB report aborts.
set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined)
add_compile_options(-g -O1 -fno-omit-frame-pointer -fsanitize=fuzzer-no-link ${sanitizers})
add_compile_definitions(TCF_SOURCE_DIR="${TCF_SOURCE_DIR}")

# The readers, compiled from their own sources (not the modules' libraries, which pull in
# OpenCV, DDS and planners the readers do not need).
file(GLOB scenario_sources ${TCF_SOURCE_DIR}/common/scenario/*.cpp)
add_library(tcf_fuzz_readers STATIC ${scenario_sources}
            ${TCF_SOURCE_DIR}/coordinator/allocation/tsplib.cpp
            ${TCF_SOURCE_DIR}/common/perception/poi_report.cpp
            ${TCF_SOURCE_DIR}/common/plot/mission_data.cpp
            ${TCF_SOURCE_DIR}/dashboard/state/recording.cpp
            ${TCF_SOURCE_DIR}/dashboard/state/message_json.cpp
            ${TCF_SOURCE_DIR}/dashboard/state/messages.cpp)
target_include_directories(tcf_fuzz_readers PUBLIC ${TCF_SOURCE_DIR} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(tcf_fuzz_readers PUBLIC Eigen3::Eigen yaml-cpp fmt::fmt
                      nlohmann_json::nlohmann_json)

file(GLOB targets ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(source ${targets})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE tcf_fuzz_readers)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${sanitizers})
endforeach()
