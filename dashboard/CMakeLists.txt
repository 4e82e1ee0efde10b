# The dashboard process (subscriber only, never writes a topic): a DDS-free state model
# (state/), the terminal view (terminal/), the web view (web/), the DDS subscription (dds/),
# MCAP recordings (record/), the live Foxglove WebSocket server (foxglove/) and the process main.
add_subdirectory(state)
add_subdirectory(terminal)
add_subdirectory(web)
add_subdirectory(dds)
add_subdirectory(record)
add_subdirectory(foxglove)

add_executable(dashboard main.cpp replay_source.cpp view_driver.cpp)
target_include_directories(dashboard PRIVATE ${TCF_SOURCE_DIR})
target_link_libraries(dashboard PRIVATE tcf_dashboard_dds tcf_dashboard_record tcf_dashboard_foxglove
                      tcf_dashboard_terminal
                      tcf_dashboard_web tcf_dashboard_state tcf_scenario CLI11::CLI11 fmt::fmt)
