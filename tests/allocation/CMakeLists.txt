# Tests of tcf_allocation: golden thesis tables, hand-computed cases, properties.
file(GLOB allocation_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(allocation_tests ${allocation_test_sources} thesis_scenarios.cpp)
target_include_directories(allocation_tests PRIVATE ${TCF_SOURCE_DIR})
target_link_libraries(allocation_tests PRIVATE tcf_allocation GTest::gtest_main)
target_compile_definitions(allocation_tests PRIVATE
  TCF_ALLOCATION_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(allocation_tests PROPERTIES TIMEOUT 120 LABELS allocation)

# The CLI commands run as a user would (needs the tcf executable).
add_executable(allocation_cli_tests cli_checks.cpp)
target_link_libraries(allocation_cli_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(allocation_cli_tests PRIVATE
  TCF_CLI_PATH="$<TARGET_FILE:tcf>"
  TCF_COORDINATOR_PATH="$<TARGET_FILE:coordinator>"
  TCF_ALLOCATION_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(allocation_cli_tests tcf coordinator)
gtest_discover_tests(allocation_cli_tests PROPERTIES TIMEOUT 120 LABELS "allocation;cli")
