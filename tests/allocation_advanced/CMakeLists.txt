# Tests of the exact and memetic allocators and the scenario generator.
file(GLOB allocation_advanced_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(allocation_advanced_tests ${allocation_advanced_test_sources} brute_force.cpp
               small_instances.cpp)
target_include_directories(allocation_advanced_tests PRIVATE ${TCF_SOURCE_DIR})
target_link_libraries(allocation_advanced_tests PRIVATE tcf_allocation GTest::gtest_main)
target_compile_definitions(allocation_advanced_tests PRIVATE
  TCF_TSPLIB_DIR="${TCF_SOURCE_DIR}/bench/tsplib")
gtest_discover_tests(allocation_advanced_tests PROPERTIES TIMEOUT 120 LABELS allocation_advanced)

# The CLI end to end: exact through tcf allocate (6T-2R optimum, MinMax, every constraint),
# the size refusal message, generate, import-tsplib --encoding depot and bench-tsplib.
set(scenarios ${TCF_SOURCE_DIR}/configs/scenarios)
set(tsplib ${TCF_SOURCE_DIR}/bench/tsplib)
add_test(NAME cli_allocate_exact
         COMMAND tcf allocate ${scenarios}/6T-2R.yaml --algorithm exact --json)
set_tests_properties(cli_allocate_exact PROPERTIES
  PASS_REGULAR_EXPRESSION "\"objective_value\": 28\\.5616" LABELS allocation_advanced)
add_test(NAME cli_allocate_exact_refuses
         COMMAND tcf allocate ${scenarios}/31T-6R.yaml --algorithm exact)
set_tests_properties(cli_allocate_exact_refuses PROPERTIES
  PASS_REGULAR_EXPRESSION "exact: 31 tasks x 6 robots with prerequisites is too large"
  LABELS allocation_advanced)
add_test(NAME cli_allocate_memetic_progress
         COMMAND tcf allocate ${scenarios}/16T-3R.yaml --algorithm memetic --iterations 50
                 --ignore prerequisites,suitability,capacity --progress -)
set_tests_properties(cli_allocate_memetic_progress PROPERTIES
  PASS_REGULAR_EXPRESSION "\\{\"algorithm\":\"memetic\",\"allocated\":16,\"objective\":320\\.90"
  LABELS allocation_advanced)
add_test(NAME cli_generate
         COMMAND tcf generate --tasks 40 --robots 4 --seed 3 --chained-share 0.3
                 --capacity-factor 1.5)
set_tests_properties(cli_generate PROPERTIES
  PASS_REGULAR_EXPRESSION "name: gen-40T-4R.*prerequisites: \\[" LABELS allocation_advanced)
add_test(NAME cli_generate_refuses_too_many_robots
         COMMAND tcf generate --tasks 10 --robots 10001)
set_tests_properties(cli_generate_refuses_too_many_robots PROPERTIES
  PASS_REGULAR_EXPRESSION "generate: robots: must be in \\[1, 10000\\]"
  LABELS allocation_advanced)
add_test(NAME cli_bench_tsplib
         COMMAND tcf bench-tsplib --instances eil51:5 --time-limit 0 --iterations 30
                 --dir ${tsplib})
set_tests_properties(cli_bench_tsplib PROPERTIES
  PASS_REGULAR_EXPRESSION "\"instance\": \"eil51\"" LABELS allocation_advanced)
