add_executable(scenario_tests scenario_load_test.cpp scenario_bad_corpus_test.cpp scenario_csv_test.cpp scenario_requests_test.cpp
               scenario_inputs_test.cpp scenario_sensing_test.cpp scenario_environment_test.cpp)
target_link_libraries(scenario_tests PRIVATE tcf_scenario tcf_environment tcf_motion_model
                      GTest::gtest_main)
target_compile_definitions(scenario_tests PRIVATE TCF_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(scenario_tests tcf)
gtest_discover_tests(scenario_tests PROPERTIES TIMEOUT 60 LABELS unit)
