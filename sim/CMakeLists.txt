tcf_add_module_subdirectories()

# The sim process: lockstep over DDS around the world library.
add_executable(sim main.cpp sim_checkpoint.cpp agent_hosts.cpp host_claims.cpp camera_publisher.cpp command_inbox.cpp control_inbox.cpp hold_schedule.cpp lockstep.cpp lockstep_control.cpp lockstep_resume.cpp
                   truth_publisher.cpp command_check.cpp control_check.cpp)
target_include_directories(sim PRIVATE ${TCF_SOURCE_DIR})
target_link_libraries(sim PRIVATE tcf_sim_world tcf_sim_camera tcf_perception_common tcf_dds
                                  tcf_scenario CLI11::CLI11 fmt::fmt)
