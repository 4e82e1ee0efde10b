# DDS Security (label "security"): the fleet through scripts/launch.sh --secure with the
# identities of scripts/make-certs.sh; writers without an identity or without the
# permission change nothing; a capture shows no topic name or payload in clear.
# DDS domains 217-222 (secure_mission_test), 224-227 (secure_clients_test), 150-151
# (secure_remote_checks_test).
add_executable(secure_mission_test secure_mission_test.cpp secure_harness.cpp
                                   ${TCF_SOURCE_DIR}/tests/hosts/hosts_harness.cpp)
target_link_libraries(secure_mission_test PRIVATE tcf_integration_harness GTest::gtest_main)
target_compile_definitions(secure_mission_test PRIVATE
  TCF_INJECT_BIN="$<TARGET_FILE:tcf_inject_malformed>")
add_dependencies(secure_mission_test sim robot_agent coordinator tcf_inject_malformed)
gtest_discover_tests(secure_mission_test
  PROPERTIES TIMEOUT 110 LABELS "security"
  ENVIRONMENT "CYCLONEDDS_URI=file://${TCF_SOURCE_DIR}/configs/dds/loopback.xml")

add_executable(secure_clients_test secure_clients_test.cpp secure_harness.cpp
                                   ${TCF_SOURCE_DIR}/tests/online/online_harness.cpp)
target_link_libraries(secure_clients_test PRIVATE tcf_integration_harness GTest::gtest_main)
add_dependencies(secure_clients_test sim robot_agent coordinator dashboard tcf)
gtest_discover_tests(secure_clients_test
  PROPERTIES TIMEOUT 150 LABELS "security"
  ENVIRONMENT "CYCLONEDDS_URI=file://${TCF_SOURCE_DIR}/configs/dds/loopback.xml")

# The access-control plugin of a middleware that skips its own checks (permissive_ac.c):
# Cyclone's stock plugin from Debian's libddsc0debian, wrapped. Without it the test skips.
find_library(TCF_STOCK_AC_LIBRARY NAMES dds_security_ac PATH_SUFFIXES libddsc0debian)
add_executable(secure_remote_checks_test secure_remote_checks_test.cpp secure_harness.cpp)
target_link_libraries(secure_remote_checks_test PRIVATE tcf_integration_harness GTest::gtest_main)
add_dependencies(secure_remote_checks_test sim robot_agent coordinator dashboard
                 tcf_inject_malformed)
set(permissive_ac "")
if(TCF_STOCK_AC_LIBRARY)
  add_library(tcf_permissive_ac MODULE permissive_ac.c)
  target_compile_definitions(tcf_permissive_ac PRIVATE
    TCF_STOCK_AC_LIBRARY="${TCF_STOCK_AC_LIBRARY}")
  target_link_libraries(tcf_permissive_ac PRIVATE CycloneDDS::ddsc ${CMAKE_DL_LIBS})
  add_dependencies(secure_remote_checks_test tcf_permissive_ac)
  set(permissive_ac "$<TARGET_FILE:tcf_permissive_ac>")
endif()
target_compile_definitions(secure_remote_checks_test PRIVATE
  TCF_INJECT_BIN="$<TARGET_FILE:tcf_inject_malformed>" TCF_PERMISSIVE_AC="${permissive_ac}")
gtest_discover_tests(secure_remote_checks_test
  PROPERTIES TIMEOUT 120 LABELS "security"
  ENVIRONMENT "CYCLONEDDS_URI=file://${TCF_SOURCE_DIR}/configs/dds/loopback.xml")
