# Tests of tcf_record (the MCAP writer): hand-checked bytes of a tiny file, CRC check values,
# a walk over every record of written files (offsets, lengths, CRCs, zstd chunks), ros2idl
# schemas, the camera frames' CDR and JPEG, and the Foxglove WebSocket protocol's frames.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
add_executable(record_tests camera_image_test.cpp foxglove_json_test.cpp mcap_reader_test.cpp
                            mcap_writer_test.cpp
                            ros2idl_test.cpp scene_view_test.cpp
                            ws_protocol_test.cpp)
target_include_directories(record_tests PRIVATE ${TCF_SOURCE_DIR})
target_link_libraries(record_tests PRIVATE tcf_record tcf_dashboard_record tcf_dashboard_foxglove
                      PkgConfig::ZSTD
                      GTest::gtest_main)
gtest_discover_tests(record_tests PROPERTIES TIMEOUT 120 LABELS record)

# A real 16T-3R mission's mission.mcap checked by the official readers from npm (labels
# record, integration; DDS domain 228, which belongs to this folder).
add_test(NAME record_mission_mcap
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mission_mcap_test.sh $<TARGET_FILE_DIR:sim>
                 ${TCF_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/mission_work)
set_tests_properties(record_mission_mcap PROPERTIES TIMEOUT 600 LABELS "record;integration")
# The campus (obstacles): its fleet/path channel decodes with the same readers and every path
# starts at its robot's pose of the step it was planned from (domain 70).
add_test(NAME record_mission_mcap_campus
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mission_mcap_test.sh $<TARGET_FILE_DIR:sim>
                 ${TCF_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/mission_campus_work campus 70)
set_tests_properties(record_mission_mcap_campus PROPERTIES TIMEOUT 600 LABELS "record;integration")

# Identical missions give identical recordings: 6T-2R twice, both mission.mcap compared
# channel by channel and byte by byte (domain 209).
add_executable(record_identical_test mission_identical_test.cpp)
target_include_directories(record_identical_test PRIVATE ${TCF_SOURCE_DIR})
target_link_libraries(record_identical_test PRIVATE tcf_integration_harness tcf_record
                      GTest::gtest_main)
add_dependencies(record_identical_test dashboard sim robot_agent coordinator)
add_test(NAME record_identical COMMAND record_identical_test)
set_tests_properties(record_identical PROPERTIES TIMEOUT 400 LABELS "record;integration"
  ENVIRONMENT "CYCLONEDDS_URI=file://${TCF_SOURCE_DIR}/configs/dds/loopback.xml")

# `dashboard --foxglove` during a real 16T-3R mission, read with Foxglove's own client from npm
# (@foxglove/ws-protocol): what arrives equals trajectory.jsonl (domain 225), and a client that
# stops reading neither stops the mission nor grows the dashboard (domain 207).
foreach(mode_domain live:225 stall:207)
  string(REPLACE ":" ";" md ${mode_domain})
  list(GET md 0 mode)
  list(GET md 1 domain)
  add_test(NAME record_foxglove_${mode}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/foxglove_live_test.sh $<TARGET_FILE_DIR:sim>
                   ${TCF_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/foxglove_${mode}_work ${mode}
                   ${domain})
  set_tests_properties(record_foxglove_${mode} PROPERTIES TIMEOUT 600 LABELS "record;integration")
endforeach()
