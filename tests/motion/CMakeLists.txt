# Unit and scenario tests of tcf_geometry and tcf_motion (no DDS, no wall-clock).
include(GoogleTest)
add_executable(tcf_motion_tests
  transforms_test.cpp
  kinematics_test.cpp
  task_path_test.cpp
  waypoint_follower_test.cpp
  kd_tree_test.cpp
  linear_program_test.cpp
  rvo_test.cpp
  crowd_planner_test.cpp
  crowd_scenarios_test.cpp
  obstacle_test.cpp
  crowd_obstacle_test.cpp
  global_route_test.cpp
  task_path_environment_test.cpp
  parked_robot_test.cpp
  crowd_trajectory_pin_test.cpp
  neighbor_lists_test.cpp)
target_link_libraries(tcf_motion_tests PRIVATE tcf_motion tcf_environment tcf_geometry tcf_scenario GTest::gtest_main)
gtest_discover_tests(tcf_motion_tests PROPERTIES TIMEOUT 120 LABELS "motion;unit")
