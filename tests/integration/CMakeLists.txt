# Multi-process fleet tests (label "integration"): whole missions over Cyclone DDS through
# scripts/launch.sh, determinism, faults. Each test uses its own DDS domain (160-179
# belong to this folder); every process a test starts is killed by pid on the way out.
add_library(tcf_integration_harness STATIC harness.cpp process_group.cpp)
target_include_directories(tcf_integration_harness PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_integration_harness PUBLIC tcf_scenario nlohmann_json::nlohmann_json fmt::fmt
                                                     GTest::gtest PRIVATE tcf_record)
target_compile_definitions(tcf_integration_harness PUBLIC
  TCF_TEST_BIN_DIR="$<TARGET_FILE_DIR:sim>"
  TCF_TEST_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/out")

# Test tool: publishes one malformed message of every kind.
add_executable(tcf_inject_malformed inject_malformed.cpp)
target_link_libraries(tcf_inject_malformed PRIVATE tcf_dds CLI11::CLI11)

set(integration_env "CYCLONEDDS_URI=file://${TCF_SOURCE_DIR}/configs/dds/loopback.xml")
function(tcf_integration_test name timeout_s)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE tcf_integration_harness GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    TCF_INJECT_BIN="$<TARGET_FILE:tcf_inject_malformed>")
  add_dependencies(${name} sim robot_agent coordinator tcf_inject_malformed)
  gtest_discover_tests(${name}
    PROPERTIES TIMEOUT ${timeout_s} LABELS "integration" ENVIRONMENT "${integration_env}")
endfunction()

tcf_integration_test(full_mission_test 180)
tcf_integration_test(determinism_test 240)
tcf_integration_test(fault_test 180)
tcf_integration_test(aerial_observation_test 180)
tcf_integration_test(environment_mission_test 300)
target_link_libraries(environment_mission_test PRIVATE tcf_environment)
