add_library(tcf_core INTERFACE)
target_include_directories(tcf_core INTERFACE ${TCF_SOURCE_DIR})
