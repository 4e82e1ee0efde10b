# Unit tests of the DDS layer (common/dds): real participants on the loopback
# configuration, each test binary in its own domain (140-149 belong to this folder).
add_executable(test_dds dds_roundtrip_test.cpp dds_config_test.cpp arrival_gate_test.cpp)
target_link_libraries(test_dds PRIVATE tcf_dds GTest::gtest_main)
gtest_discover_tests(test_dds
  PROPERTIES TIMEOUT 60 LABELS "dds"
  ENVIRONMENT "CYCLONEDDS_URI=file://${TCF_SOURCE_DIR}/configs/dds/loopback.xml")

# The pure validators of received samples (sim's are compiled into the sim executable).
add_executable(test_sample_check sample_check_test.cpp poi_messages_test.cpp frame_check_test.cpp
                                 host_check_test.cpp host_claims_test.cpp
                                 ${TCF_SOURCE_DIR}/sim/host_claims.cpp
                                 fleet_sample_check_test.cpp dashboard_sample_check_test.cpp
                                 ${TCF_SOURCE_DIR}/sim/command_check.cpp
                                 ${TCF_SOURCE_DIR}/sim/control_check.cpp)
target_link_libraries(test_sample_check PRIVATE tcf_agent tcf_mission tcf_dashboard_dds
                                                GTest::gtest_main)
gtest_discover_tests(test_sample_check PROPERTIES TIMEOUT 30)
