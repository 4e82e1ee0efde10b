tcf_add_module_subdirectories()

# The coordinator process.
add_executable(coordinator main.cpp)
target_include_directories(coordinator PRIVATE ${TCF_SOURCE_DIR})
target_link_libraries(coordinator PRIVATE tcf_mission tcf_dds CLI11::CLI11)
