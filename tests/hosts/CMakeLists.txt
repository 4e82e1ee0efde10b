# Emulated hosts (label "hosts"): the fleet through scripts/launch.sh --hosts, one network
# namespace per process on a bridge, with packet loss and a partition. Needs root and
# `ip netns`; without them each test skips and says why. DDS domains 210-216 and 229
# (tests/dds_domains.hpp).
function(tcf_hosts_test name timeout_s)
  add_executable(${name} ${name}.cpp hosts_harness.cpp)
  target_link_libraries(${name} PRIVATE tcf_integration_harness GTest::gtest_main)
  add_dependencies(${name} sim robot_agent coordinator)
  gtest_discover_tests(${name}
    PROPERTIES TIMEOUT ${timeout_s} LABELS "hosts" ENVIRONMENT "${integration_env}")
endfunction()

set(integration_env "CYCLONEDDS_URI=file://${TCF_SOURCE_DIR}/configs/dds/loopback.xml")
tcf_hosts_test(hosts_mission_test 110)
tcf_hosts_test(hosts_cleanup_test 60)
