tcf_add_module_subdirectories()

# The robot_agent process.
add_executable(robot_agent main.cpp)
target_include_directories(robot_agent PRIVATE ${TCF_SOURCE_DIR})
target_link_libraries(robot_agent PRIVATE tcf_agent tcf_dds CLI11::CLI11)
