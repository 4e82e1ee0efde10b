# Motion library (no DDS): kinematic models (Section 4.1), task paths (Section 4.2),
# collision avoidance (Appendix A3 RVO, ORCA) and the CrowdPlanner facade.
add_library(tcf_motion
  kinematics.cpp
  task_path.cpp
  waypoint_follower.cpp
  kd_tree.cpp
  linear_program.cpp
  orca.cpp
  rvo.cpp
  worker_pool.cpp
  crowd_planner.cpp
  crowd_step.cpp
  crowd_scenarios.cpp)
target_include_directories(tcf_motion PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_motion PUBLIC tcf_scenario tcf_geometry tcf_core Eigen3::Eigen
                                        Threads::Threads)
set_property(GLOBAL APPEND PROPERTY TCF_CLI_LIBS tcf_motion)
