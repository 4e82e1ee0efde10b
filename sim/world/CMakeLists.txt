# World state of the sim (no DDS): bodies integrated with the motion library's kinematic
# models, separation and obstacle clearance monitors, trajectory log.
add_library(tcf_sim_world world.cpp separation.cpp obstacle_clearance.cpp
            trajectory_log.cpp)
target_include_directories(tcf_sim_world PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_sim_world PUBLIC tcf_motion_model tcf_scenario tcf_environment tcf_trajectory tcf_core PRIVATE fmt::fmt)
