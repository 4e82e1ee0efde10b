# Tests of tcf_plot: the SVG writer, axes and each plot, parsed back as XML (tinyxml2).
find_package(tinyxml2 REQUIRED)
file(GLOB plot_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(REMOVE_ITEM plot_test_sources ${CMAKE_CURRENT_SOURCE_DIR}/aerial_mission_plot_test.cpp)
add_executable(plot_tests ${plot_test_sources})
target_include_directories(plot_tests PRIVATE ${TCF_SOURCE_DIR})
target_link_libraries(plot_tests PRIVATE tcf_plot tcf_allocation tinyxml2::tinyxml2
                      GTest::gtest_main)
gtest_discover_tests(plot_tests PROPERTIES TIMEOUT 120 LABELS plot)
add_test(NAME plot_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_plot_test.sh $<TARGET_FILE:tcf>
         ${TCF_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_work)
set_tests_properties(plot_cli PROPERTIES TIMEOUT 120 LABELS plot)
# tcf allocate --progress FILE (every algorithm) into tcf plot convergence; xmllint parses.
add_test(NAME plot_cli_progress COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_progress_test.sh
         $<TARGET_FILE:tcf> ${TCF_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_progress_work)
set_tests_properties(plot_cli_progress PROPERTIES TIMEOUT 120 LABELS "plot;allocation")

# A live RB5-replica mission (labels integration, plot; DDS domain 186): raw POI detections
# in the report and one dot per detection in `tcf plot mission`.
add_executable(plot_aerial_mission_test aerial_mission_plot_test.cpp)
target_include_directories(plot_aerial_mission_test PRIVATE ${TCF_SOURCE_DIR})
target_link_libraries(plot_aerial_mission_test PRIVATE tcf_integration_harness tcf_perception
                      tinyxml2::tinyxml2 GTest::gtest_main)
target_compile_definitions(plot_aerial_mission_test PRIVATE TCF_CLI_BIN="$<TARGET_FILE:tcf>")
add_dependencies(plot_aerial_mission_test tcf sim robot_agent coordinator)
add_test(NAME plot_aerial_mission_test COMMAND plot_aerial_mission_test)
set_tests_properties(plot_aerial_mission_test PROPERTIES
  TIMEOUT 180 LABELS "integration;plot"
  ENVIRONMENT "CYCLONEDDS_URI=file://${TCF_SOURCE_DIR}/configs/dds/loopback.xml")
