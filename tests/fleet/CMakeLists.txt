# Unit tests of the fleet's process libraries without DDS traffic: the sim's world
# (integration, separation, trajectory log), the coordinator's mission book and report
# pieces, the agent's usage measure.
add_executable(test_fleet world_test.cpp trajectory_log_test.cpp mission_tracker_test.cpp
                          path_usage_test.cpp robot_usage_test.cpp)
target_link_libraries(test_fleet PRIVATE tcf_sim_world tcf_mission tcf_agent GTest::gtest_main)
gtest_discover_tests(test_fleet PROPERTIES TIMEOUT 60 LABELS "fleet")
