# Re-plan benchmark: replan() time on 16T-3R and 1000 x 50, makespan against a
# from-scratch plan of the same remainder. Prints JSON (docs/benchmarks/replan.md).
add_executable(bench_replan bench_replan.cpp mission_state.cpp)
target_include_directories(bench_replan PRIVATE ${TCF_SOURCE_DIR})
target_link_libraries(bench_replan PRIVATE tcf_allocation CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(bench_replan PRIVATE TCF_SOURCE_DIR="${TCF_SOURCE_DIR}")
