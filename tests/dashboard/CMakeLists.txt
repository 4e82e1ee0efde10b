# Tests of the dashboard: state model and tables from recorded messages, recordings,
# terminal view, web server (HTTP on 127.0.0.1), the DDS subscription, and the browser test.
file(GLOB dashboard_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(REMOVE_ITEM dashboard_test_sources ${CMAKE_CURRENT_SOURCE_DIR}/mission_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/poi_mission_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/subscriber_only_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/replan_live_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/paths_mission_test.cpp)
add_executable(dashboard_tests ${dashboard_test_sources})
target_include_directories(dashboard_tests PRIVATE ${TCF_SOURCE_DIR})
target_link_libraries(dashboard_tests PRIVATE tcf_dashboard_state tcf_dashboard_terminal
                      tcf_dashboard_web tcf_dashboard_dds tcf_dashboard_synthetic PkgConfig::HTTPLIB
                      GTest::gtest_main)
gtest_discover_tests(dashboard_tests PROPERTIES TIMEOUT 120 LABELS dashboard)

# Fleet tests (labels integration, dashboard): a live 6T-2R mission with the dashboard
# attached, a live RB5-replica mission (POI table vs report, domain 188), the campus mission's
# global paths on fleet/path (domain 65), the browser test
# on a recorded 16T-3R mission, and the subscriber-only check. They use the integration
# harness (tests/integration) and DDS domains 180-189, which belong to this folder. One
# test per executable, added with add_test so both labels stick; a GTEST_SKIP (no
# chromium) is reported by ctest as skipped.
set(dashboard_fleet_env "CYCLONEDDS_URI=file://${TCF_SOURCE_DIR}/configs/dds/loopback.xml")
foreach(name mission_test poi_mission_test browser_test subscriber_only_test paths_mission_test)
  add_executable(dashboard_${name} ${name}.cpp)
  target_include_directories(dashboard_${name} PRIVATE ${TCF_SOURCE_DIR})
  target_link_libraries(dashboard_${name} PRIVATE tcf_integration_harness tcf_dds
                        PkgConfig::HTTPLIB GTest::gtest_main)
  target_compile_definitions(dashboard_${name}
                             PRIVATE TCF_DASHBOARD_BIN="$<TARGET_FILE:dashboard>")
  add_dependencies(dashboard_${name} dashboard sim robot_agent coordinator)
  if(name STREQUAL "browser_test" OR name STREQUAL "paths_mission_test")
    target_link_libraries(dashboard_${name} PRIVATE tcf_dashboard_synthetic tcf_dashboard_dds)
  endif()
  add_test(NAME dashboard_${name} COMMAND dashboard_${name})
  set_tests_properties(dashboard_${name} PROPERTIES
    TIMEOUT 240 LABELS "integration;dashboard" ENVIRONMENT "${dashboard_fleet_env}"
    SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endforeach()

# The dashboard live on re-plans (domain 223): a
# publisher inside the test writes replans, replies, sequences and statuses; only the
# dashboard process is started.
add_executable(dashboard_replan_live_test replan_live_test.cpp)
target_include_directories(dashboard_replan_live_test PRIVATE ${TCF_SOURCE_DIR})
target_link_libraries(dashboard_replan_live_test PRIVATE tcf_integration_harness tcf_dds
                      PkgConfig::HTTPLIB GTest::gtest_main)
target_compile_definitions(dashboard_replan_live_test
                           PRIVATE TCF_DASHBOARD_BIN="$<TARGET_FILE:dashboard>")
add_dependencies(dashboard_replan_live_test dashboard)
add_test(NAME dashboard_replan_live_test COMMAND dashboard_replan_live_test)
set_tests_properties(dashboard_replan_live_test PROPERTIES
  TIMEOUT 120 LABELS "integration;dashboard" ENVIRONMENT "${dashboard_fleet_env}")
