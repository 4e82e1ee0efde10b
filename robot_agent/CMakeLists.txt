# Adds every subfolder that has its own CMakeLists.txt (one module each).
file(GLOB children RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
list(SORT children)
foreach(child ${children})
  get_filename_component(dir ${child} DIRECTORY)
  add_subdirectory(${dir})
endforeach()

# The robot_agent process.
add_executable(robot_agent main.cpp)
target_include_directories(robot_agent PRIVATE ${TCF_SOURCE_DIR})
target_link_libraries(robot_agent PRIVATE tcf_agent tcf_dds CLI11::CLI11)
