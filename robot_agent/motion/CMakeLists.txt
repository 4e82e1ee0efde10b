# Motion library (no DDS): collision avoidance (Appendix A3 RVO, ORCA) and the CrowdPlanner
# facade, over the kinematic models and task paths of common/motion.
add_library(tcf_motion
  waypoint_follower.cpp
  global_route.cpp
  kd_tree.cpp
  neighbor_lists.cpp
  linear_program.cpp
  obstacle_set.cpp
  orca_obstacle.cpp
  roadmap.cpp
  rvo.cpp
  worker_pool.cpp
  crowd_planner.cpp
  crowd_step.cpp
  crowd_scenarios.cpp
  rvo2_examples.cpp)
target_include_directories(tcf_motion PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_motion PUBLIC tcf_motion_model tcf_environment tcf_scenario tcf_geometry tcf_core Eigen3::Eigen
                                        Threads::Threads nlohmann_json::nlohmann_json)
set_property(GLOBAL APPEND PROPERTY TCF_CLI_LIBS tcf_motion)
# sqrt without the errno branch (the value is the same correctly rounded one).
target_compile_options(tcf_motion PRIVATE -fno-math-errno)
