# Tests of tcf_plot: the SVG writer, axes and each plot, parsed back as XML (tinyxml2).
find_package(tinyxml2 REQUIRED)
file(GLOB plot_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(plot_tests ${plot_test_sources})
target_include_directories(plot_tests PRIVATE ${TCF_SOURCE_DIR})
target_link_libraries(plot_tests PRIVATE tcf_plot tcf_allocation tinyxml2::tinyxml2
                      GTest::gtest_main)
gtest_discover_tests(plot_tests PROPERTIES TIMEOUT 120 LABELS plot)
add_test(NAME plot_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_plot_test.sh $<TARGET_FILE:tcf>
         ${TCF_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_work)
set_tests_properties(plot_cli PROPERTIES TIMEOUT 120 LABELS plot)
