# The robot agent's nodes (thesis Table 5.2) as classes over the motion library and DDS.
add_library(tcf_agent agent_host.cpp agent_journal.cpp journal_decode.cpp journal_encode.cpp journal_record.cpp frame_check.cpp local_truth_check.cpp poi_observer.cpp pose_reporter.cpp robot_agent.cpp robot_usage.cpp avoidance_planner.cpp
                      path_publisher.cpp status_task_manager.cpp task_list_subscriber.cpp velocity_publisher.cpp
                      sequence_check.cpp)
target_include_directories(tcf_agent PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_agent PUBLIC tcf_dds tcf_motion tcf_environment tcf_perception tcf_scenario
                      PRIVATE tcf_poi_messages fmt::fmt)
