# Allocation benchmarks (thesis Section 3.3.1 targets): GrdTA time on eil51-m5 and at scale,
# GenTA time per iteration, GrdGenTA quality with a 2 s limit over 10 seeds; --fleet: reading
# and GrdTA on generated 1000 x 50 / 4000 x 1000 / 50000 x 10000 missions. Prints JSON.
add_executable(bench_allocation bench_allocation.cpp fleet_sizes.cpp)
target_include_directories(bench_allocation PRIVATE ${TCF_SOURCE_DIR})
target_link_libraries(bench_allocation PRIVATE tcf_allocation CLI11::CLI11
                      nlohmann_json::nlohmann_json)
target_compile_definitions(bench_allocation PRIVATE
  TCF_EIL51_PATH="${TCF_SOURCE_DIR}/tests/allocation/data/eil51.tsp")
