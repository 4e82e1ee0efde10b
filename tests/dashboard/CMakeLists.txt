# Tests of the dashboard: state model and tables from recorded messages, recordings,
# terminal view, web server (HTTP on 127.0.0.1), the DDS subscription, and the browser test.
file(GLOB dashboard_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(dashboard_tests ${dashboard_test_sources})
target_include_directories(dashboard_tests PRIVATE ${TCF_SOURCE_DIR})
target_link_libraries(dashboard_tests PRIVATE tcf_dashboard_state tcf_dashboard_terminal
                      tcf_dashboard_web PkgConfig::HTTPLIB GTest::gtest_main)
gtest_discover_tests(dashboard_tests PROPERTIES TIMEOUT 120 LABELS dashboard)
