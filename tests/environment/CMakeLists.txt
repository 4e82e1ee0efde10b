# Unit and property tests of tcf_geometry's polygons and tcf_environment (no DDS, no clock).
include(GoogleTest)
add_executable(tcf_environment_tests planner_test.cpp polygon_test.cpp inflate_test.cpp
               grid_polygons_test.cpp planner_property_test.cpp cost_table_test.cpp
               environment_validate_test.cpp)
target_link_libraries(tcf_environment_tests PRIVATE tcf_environment tcf_motion_model
                      GTest::gtest_main)
gtest_discover_tests(tcf_environment_tests PROPERTIES TIMEOUT 120 LABELS "environment;unit")
