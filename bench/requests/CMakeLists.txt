# Request storms: bench_requests writes N requests from one process;
# request_burst.sh starts N `tcf request` processes (or bench_requests with --one-process)
# against a mission it launches. JSON on stdout.
add_executable(bench_requests bench_requests.cpp)
target_link_libraries(bench_requests PRIVATE tcf_dds CLI11::CLI11 nlohmann_json::nlohmann_json
                                             fmt::fmt)
