# Benchmarks of the exact and memetic allocators; results and how to run them in
# docs/benchmarks/allocation_advanced.md. The TSPLIB benchmark itself is `tcf bench-tsplib`.
foreach(bench convergence_bench scale_bench)
  add_executable(${bench} ${bench}.cpp)
  target_include_directories(${bench} PRIVATE ${TCF_SOURCE_DIR})
  target_link_libraries(${bench} PRIVATE tcf_allocation CLI11::CLI11 nlohmann_json::nlohmann_json)
endforeach()
target_link_libraries(convergence_bench PRIVATE tcf_plot)
