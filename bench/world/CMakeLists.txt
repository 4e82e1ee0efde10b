# Per-step cost of the sim's obstacle clearance check at 1000 robots: empty
# world, the campus obstacles, the warehouse map. Prints JSON.
add_executable(bench_obstacle_clearance bench_obstacle_clearance.cpp)
target_include_directories(bench_obstacle_clearance PRIVATE ${TCF_SOURCE_DIR})
target_compile_definitions(bench_obstacle_clearance PRIVATE TCF_SOURCE_DIR="${TCF_SOURCE_DIR}")
target_link_libraries(bench_obstacle_clearance PRIVATE tcf_sim_world nlohmann_json::nlohmann_json)
