# The dashboard's state model (no DDS): input messages mirroring the IDL topics, the state
# they build (plan_state: sequences, re-plans, request replies), its tables and JSON views,
# and their JSON forms.
add_library(tcf_dashboard_state dashboard_state.cpp environment_json.cpp message_json.cpp messages.cpp plan_state.cpp
                                state_json.cpp tables.cpp task_changes.cpp
                                web_frames.cpp)
target_include_directories(tcf_dashboard_state PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_dashboard_state PUBLIC tcf_scenario tcf_core Eigen3::Eigen
                      nlohmann_json::nlohmann_json PRIVATE tcf_environment tcf_motion_model tcf_plot fmt::fmt)

# A seeded synthetic many-robot mission as dashboard messages: the 1000-robot test and
# benchmark replay it without running 1000 agents.
add_library(tcf_dashboard_synthetic synthetic_fleet.cpp)
target_include_directories(tcf_dashboard_synthetic PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_dashboard_synthetic PUBLIC tcf_dashboard_state)
