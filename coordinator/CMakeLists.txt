# Adds every subfolder that has its own CMakeLists.txt (one module each).
file(GLOB children RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
list(SORT children)
foreach(child ${children})
  get_filename_component(dir ${child} DIRECTORY)
  add_subdirectory(${dir})
endforeach()

# The coordinator process.
add_executable(coordinator main.cpp)
target_include_directories(coordinator PRIVATE ${TCF_SOURCE_DIR})
target_link_libraries(coordinator PRIVATE tcf_mission tcf_dds CLI11::CLI11)
