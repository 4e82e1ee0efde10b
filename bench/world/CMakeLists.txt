# Per-step cost of the sim's obstacle clearance check at 1000 robots: empty
# world, the campus obstacles, the warehouse map. Prints JSON.
add_executable(bench_obstacle_clearance bench_obstacle_clearance.cpp)
target_include_directories(bench_obstacle_clearance PRIVATE ${TCF_SOURCE_DIR})
target_compile_definitions(bench_obstacle_clearance PRIVATE TCF_SOURCE_DIR="${TCF_SOURCE_DIR}")
target_link_libraries(bench_obstacle_clearance PRIVATE tcf_sim_world nlohmann_json::nlohmann_json)

# Per-step cost of the sim's checkpoint at 3, 100 and 1000 robots (docs/benchmarks/restart.md).
add_executable(bench_checkpoint bench_checkpoint.cpp ${TCF_SOURCE_DIR}/sim/sim_checkpoint.cpp
                                ${TCF_SOURCE_DIR}/sim/camera_publisher.cpp)
target_include_directories(bench_checkpoint PRIVATE ${TCF_SOURCE_DIR})
target_link_libraries(bench_checkpoint PRIVATE tcf_sim_world tcf_sim_camera tcf_perception_common
                                               tcf_dds tcf_scenario nlohmann_json::nlohmann_json
                                               fmt::fmt)
