# Scenario model: types, YAML/CSV readers, validation (no DDS).
add_library(tcf_scenario scenario.cpp task_cost.cpp yaml_reader.cpp config_tables.cpp scenario_io.cpp scenario_validate.cpp scenario_writer.cpp thesis_csv.cpp task_yaml.cpp scenario_requests.cpp sensing_yaml.cpp
            pgm_image.cpp occupancy_map.cpp environment_yaml.cpp)
target_include_directories(tcf_scenario PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_scenario PUBLIC tcf_core Eigen3::Eigen PRIVATE tcf_geometry yaml-cpp fmt::fmt)
set_property(GLOBAL APPEND PROPERTY TCF_CLI_LIBS tcf_scenario)
