# Tests of tcf_trajectory: the JSON line of a hand-made step, exact round trips of seeded
# steps through the compact codec and file, what a damaged file says, and a real mission's
# compact log expanded to the shipped 6T-2R trajectory's bytes (domain kCompactTrajectory).
add_executable(trajectory_tests trajectory_codec_test.cpp compact_file_test.cpp)
target_include_directories(trajectory_tests PRIVATE ${TCF_SOURCE_DIR})
target_link_libraries(trajectory_tests PRIVATE tcf_trajectory tcf_geometry GTest::gtest_main)
gtest_discover_tests(trajectory_tests PROPERTIES TIMEOUT 120 LABELS trajectory)

add_test(NAME trajectory_compact_mission
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compact_mission_test.sh $<TARGET_FILE_DIR:sim>
                 ${TCF_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/compact_mission_work 184)
set_tests_properties(trajectory_compact_mission PROPERTIES TIMEOUT 600 LABELS "trajectory;integration")
