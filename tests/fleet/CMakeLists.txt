# Unit tests of the fleet's process libraries without DDS traffic: the sim's world
# (integration, separation, trajectory log, checkpoints), the coordinator's mission book and report
# pieces, the agent's usage measure.
add_executable(test_fleet world_test.cpp obstacle_clearance_test.cpp trajectory_log_test.cpp
                          mission_tracker_test.cpp online_mission_test.cpp progress_watch_test.cpp
                          path_usage_test.cpp robot_usage_test.cpp idle_yield_test.cpp
                          request_reach_test.cpp checkpoint_test.cpp agent_journal_test.cpp
                          lost_neighbour_test.cpp poi_book_test.cpp)
target_link_libraries(test_fleet PRIVATE tcf_sim_world tcf_mission tcf_agent GTest::gtest_main)
gtest_discover_tests(test_fleet PROPERTIES TIMEOUT 60 LABELS "fleet")

# Every process answers --help with exit 0, and bad input with exit 2 naming the file at fault.
set(bad_input ${CMAKE_CURRENT_SOURCE_DIR}/expect_bad_input.sh)
set(missing /nonexistent/scenario.yaml)
add_test(NAME sim_missing_scenario_exits_2
         COMMAND bash ${bad_input} ${missing} $<TARGET_FILE:sim> --scenario ${missing})
add_test(NAME coordinator_missing_scenario_exits_2
         COMMAND bash ${bad_input} ${missing} $<TARGET_FILE:coordinator> --scenario ${missing})
add_test(NAME robot_agent_missing_scenario_exits_2
         COMMAND bash ${bad_input} ${missing} $<TARGET_FILE:robot_agent> --id 0 --scenario ${missing})
add_test(NAME robot_agent_bad_id_exits_2
         COMMAND bash ${bad_input} --id $<TARGET_FILE:robot_agent> --id -3
                 --scenario ${TCF_SOURCE_DIR}/configs/scenarios/6T-2R.yaml)
foreach(exe sim robot_agent coordinator)
  add_test(NAME ${exe}_help COMMAND $<TARGET_FILE:${exe}> --help)
  set_tests_properties(${exe}_help ${exe}_missing_scenario_exits_2 PROPERTIES LABELS "fleet"
                       TIMEOUT 20)
endforeach()
set_tests_properties(robot_agent_bad_id_exits_2 PROPERTIES LABELS "fleet" TIMEOUT 20)
# A restarted agent whose journal does not hold: exit 2 naming the file, before joining DDS.
set(not_a_journal ${CMAKE_CURRENT_BINARY_DIR}/not_a_journal.bin)
file(WRITE ${not_a_journal} "not a journal\n")
add_test(NAME robot_agent_bad_journal_exits_2
         COMMAND bash ${bad_input} "${not_a_journal}: no whole header: not an agent journal"
                 $<TARGET_FILE:robot_agent> --id 0 --journal ${not_a_journal} --resume
                 --scenario ${TCF_SOURCE_DIR}/configs/scenarios/6T-2R.yaml)
set_tests_properties(robot_agent_bad_journal_exits_2 PROPERTIES LABELS "fleet" TIMEOUT 20)

# The launcher passes a process's bad-input exit on at once (exit 2, the flag named) instead
# of leaving the others to time out: an agent's flag (domain 178) and the sim's (domain 179).
set(launch bash ${TCF_SOURCE_DIR}/scripts/launch.sh ${TCF_SOURCE_DIR}/configs/scenarios/6T-2R.yaml
    --bin ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
add_test(NAME launch_agent_bad_input_exits_2
         COMMAND bash ${bad_input} --pose-noise-m ${launch} --pose-noise-m 20 --domain 178
                 --out ${CMAKE_CURRENT_BINARY_DIR}/launch_bad_agent)
add_test(NAME launch_sim_bad_input_exits_2
         COMMAND bash ${bad_input} --dt ${launch} --dt 0 --domain 179
                 --out ${CMAKE_CURRENT_BINARY_DIR}/launch_bad_sim)
set_tests_properties(launch_agent_bad_input_exits_2 launch_sim_bad_input_exits_2 PROPERTIES
  LABELS "fleet" TIMEOUT 60
  ENVIRONMENT "CYCLONEDDS_URI=file://${TCF_SOURCE_DIR}/configs/dds/loopback.xml")
