# Tests of the exact and memetic allocators and the scenario generator (issue 5).
file(GLOB allocation_advanced_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(allocation_advanced_tests ${allocation_advanced_test_sources} brute_force.cpp
               small_instances.cpp)
target_include_directories(allocation_advanced_tests PRIVATE ${TCF_SOURCE_DIR})
target_link_libraries(allocation_advanced_tests PRIVATE tcf_allocation GTest::gtest_main)
target_compile_definitions(allocation_advanced_tests PRIVATE
  TCF_TSPLIB_DIR="${TCF_SOURCE_DIR}/../shared/benchmarks/tsplib")
gtest_discover_tests(allocation_advanced_tests PROPERTIES TIMEOUT 120 LABELS allocation_advanced)
