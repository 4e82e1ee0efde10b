# The coordinator's mission layer (thesis Table 5.1): system monitor, mission planner,
# mission tracker and report, over the allocation library and DDS.
add_library(tcf_mission coordinator.cpp mission_planner.cpp mission_report.cpp
                        journal.cpp online_channels.cpp online_mission.cpp
                        mission_tracker.cpp path_usage.cpp system_monitor.cpp
                        poi_sample_check.cpp request_check.cpp
                        fleet_sample_check.cpp progress_watch.cpp task_reach.cpp
                        process_restarts.cpp poi_book.cpp)
target_include_directories(tcf_mission PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_mission PUBLIC tcf_dds tcf_allocation tcf_motion_model
                                         tcf_perception_common tcf_poi_messages tcf_scenario
                                         nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
