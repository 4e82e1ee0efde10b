# Environment planning benchmark: all-pairs path costs of 500 places on a
# 1000 x 1000-cell warehouse map and on a 100-building campus. Prints JSON.
add_executable(bench_environment bench_environment.cpp)
target_include_directories(bench_environment PRIVATE ${TCF_SOURCE_DIR})
target_link_libraries(bench_environment PRIVATE tcf_environment CLI11::CLI11
                      nlohmann_json::nlohmann_json)
