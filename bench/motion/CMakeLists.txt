# Crowd benchmark (circle scenario, RVO vs ORCA, 1 and 2 threads; RVO2's Blocks and Roadmap
# examples with --scenarios). Not part of ctest: it runs for minutes.
# See docs/benchmarks/motion.md.
add_executable(bench_motion_crowd bench_crowd.cpp)
target_include_directories(bench_motion_crowd PRIVATE ${TCF_SOURCE_DIR})
target_link_libraries(bench_motion_crowd PRIVATE tcf_motion CLI11::CLI11
                                                 nlohmann_json::nlohmann_json)
