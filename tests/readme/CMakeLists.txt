# The README's commands, run exactly as printed (tests/readme/readme_commands_test.sh): the
# main job, its plot and POI evaluation, the dashboard watching the next run. They use DDS
# domain 0 and port 8080 as printed, inside a network namespace the test creates.
add_test(NAME readme_commands
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_commands_test.sh
                 $<TARGET_FILE_DIR:tcf> ${TCF_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(readme_commands PROPERTIES TIMEOUT 420 LABELS "integration;readme")
