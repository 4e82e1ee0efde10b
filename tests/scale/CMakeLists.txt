# Fleet scale (label "scale"): many agents in one process give the same trajectories as one
# process per robot, a generated 100-robot fleet in 4 processes completes, and robot id lists
# parse; the seed-7 fleet whose parked robots once stalled completes. DDS domains 113-119
# belong to this folder; every process a test starts is killed by pid on the way out.
set(scale_env "CYCLONEDDS_URI=file://${TCF_SOURCE_DIR}/configs/dds/loopback.xml")
add_executable(scale_mission_test scale_mission_test.cpp)
target_link_libraries(scale_mission_test PRIVATE tcf_integration_harness GTest::gtest_main)
add_dependencies(scale_mission_test sim robot_agent coordinator tcf)
gtest_discover_tests(scale_mission_test
  PROPERTIES TIMEOUT 240 LABELS "scale" ENVIRONMENT "${scale_env}")

add_executable(robot_ids_test robot_ids_test.cpp)
target_link_libraries(robot_ids_test PRIVATE tcf_agent GTest::gtest_main)
gtest_discover_tests(robot_ids_test PROPERTIES TIMEOUT 30 LABELS "scale")
