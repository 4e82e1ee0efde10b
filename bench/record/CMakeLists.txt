# Recording benchmarks: bench_record_fleet writes a seeded synthetic 1000-robot mission's
# Foxglove views (/tf, /scene, /log) through the MCAP recorder and prints JSON;
# bench_record.sh measures a real mission with and without recording (docs/benchmarks.md).
add_executable(bench_record_fleet bench_record_fleet.cpp)
target_include_directories(bench_record_fleet PRIVATE ${TCF_SOURCE_DIR})
target_link_libraries(bench_record_fleet PRIVATE tcf_dashboard_dds tcf_record
                      tcf_dashboard_synthetic CLI11::CLI11 nlohmann_json::nlohmann_json)
