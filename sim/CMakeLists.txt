# Adds every subfolder that has its own CMakeLists.txt (one module each).
file(GLOB children RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
list(SORT children)
foreach(child ${children})
  get_filename_component(dir ${child} DIRECTORY)
  add_subdirectory(${dir})
endforeach()

# The sim process: lockstep over DDS around the world library.
add_executable(sim main.cpp command_inbox.cpp lockstep.cpp truth_publisher.cpp)
target_include_directories(sim PRIVATE ${TCF_SOURCE_DIR})
target_link_libraries(sim PRIVATE tcf_sim_world tcf_dds tcf_scenario CLI11::CLI11 fmt::fmt)
