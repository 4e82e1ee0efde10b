# Online coordination over DDS (label "online"): robots lost at exact steps (--fail) and
# killed, run-time requests and scripted events, POIs that become ground tasks, and a
# coordinator killed and restarted. Each test uses its own DDS domain (190-209 belong to
# this folder); every process a test starts is killed by pid on the way out.
set(online_env "CYCLONEDDS_URI=file://${TCF_SOURCE_DIR}/configs/dds/loopback.xml")
function(tcf_online_test name timeout_s)
  add_executable(${name} ${name}.cpp online_harness.cpp)
  target_link_libraries(${name} PRIVATE tcf_integration_harness GTest::gtest_main)
  add_dependencies(${name} sim robot_agent coordinator tcf)
  gtest_discover_tests(${name}
    PROPERTIES TIMEOUT ${timeout_s} LABELS "online" ENVIRONMENT "${online_env}")
endfunction()

tcf_online_test(replan_test 240)
tcf_online_test(request_test 240)
tcf_online_test(request_burst_test 240)
tcf_online_test(poi_tasks_test 300)
tcf_online_test(respawn_test 240)
tcf_online_test(restart_test 900)
tcf_online_test(agent_restart_test 900)
