# Whole-fleet benchmark: missions through scripts/launch.sh, wall time and step rate.
add_executable(bench_fleet bench_fleet.cpp scale_missions.cpp)
target_link_libraries(bench_fleet PRIVATE tcf_integration_harness CLI11::CLI11)
add_dependencies(bench_fleet sim robot_agent coordinator tcf)

# Per-step cost of an agent process's journal, from a journal robot_agent wrote
# (docs/benchmarks/restart.md).
add_executable(bench_agent_journal bench_agent_journal.cpp)
target_link_libraries(bench_agent_journal PRIVATE tcf_agent nlohmann_json::nlohmann_json)
