# Dashboard benchmark: a seeded synthetic 1000-robot mission through the state,
# the web frames and the terminal view. Prints JSON (docs/benchmarks/dashboard.md).
add_executable(bench_dashboard bench_dashboard.cpp)
target_include_directories(bench_dashboard PRIVATE ${TCF_SOURCE_DIR})
target_link_libraries(bench_dashboard PRIVATE tcf_dashboard_synthetic tcf_dashboard_state
                      tcf_dashboard_terminal CLI11::CLI11 nlohmann_json::nlohmann_json)
