# Perception benchmarks: per-frame detection + localisation time, and offline accuracy
# runs of whole scenarios (render -> detect -> localise -> filter -> evaluate).
add_executable(perception_offline perception_offline.cpp)
target_link_libraries(perception_offline PRIVATE tcf_perception_harness CLI11::CLI11
                      nlohmann_json::nlohmann_json)
add_executable(bench_perception_frame bench_perception_frame.cpp)
target_link_libraries(bench_perception_frame PRIVATE tcf_perception_harness CLI11::CLI11
                      nlohmann_json::nlohmann_json)
add_executable(bench_sensing_sweep bench_sensing_sweep.cpp)
target_link_libraries(bench_sensing_sweep PRIVATE tcf_perception_harness CLI11::CLI11
                      nlohmann_json::nlohmann_json)
