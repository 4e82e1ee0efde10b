add_library(tcf_core INTERFACE)
target_include_directories(tcf_core INTERFACE ${TCF_SOURCE_DIR})
target_link_libraries(tcf_core INTERFACE CLI11::CLI11)  # command_line.hpp
