# Tests of tcf_perception(_common), tcf_sim_camera and the offline aerial-observation harness.

# Offline aerial observation (the sim's renderer + the agent's localiser over a trajectory),
# for tests and benchmarks without the DDS fleet.
add_library(tcf_perception_harness harness/synthetic_flight.cpp harness/aerial_observation.cpp
            harness/offline_run.cpp)
target_include_directories(tcf_perception_harness PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_perception_harness PUBLIC tcf_perception tcf_sim_camera tcf_motion_model
                      tcf_scenario)
file(GLOB perception_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(perception_tests ${perception_test_sources})
target_include_directories(perception_tests PRIVATE ${TCF_SOURCE_DIR})
target_link_libraries(perception_tests PRIVATE tcf_perception_harness PkgConfig::APRILTAG
                      GTest::gtest_main)
target_compile_definitions(perception_tests PRIVATE TCF_CLI_PATH="$<TARGET_FILE:tcf>")
add_dependencies(perception_tests tcf)
gtest_discover_tests(perception_tests PROPERTIES TIMEOUT 120 LABELS perception)
