# The sim's trajectory log as data (no DDS): one step's record, its JSON line (the
# reference text of trajectory.jsonl) and the compact binary form (trajectory.tcft) that
# expands to the same bytes.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
add_library(tcf_trajectory trajectory_step.cpp trajectory_codec.cpp compact_trajectory_file.cpp)
target_include_directories(tcf_trajectory PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_trajectory PUBLIC tcf_core PRIVATE tcf_geometry fmt::fmt PkgConfig::ZSTD)
set_property(GLOBAL APPEND PROPERTY TCF_CLI_LIBS tcf_trajectory)
