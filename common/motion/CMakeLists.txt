# What more than one process needs of motion: the kinematic models (Section 4.1; the sim
# integrates with them, the agent controls with them) and the task paths (Section 4.2; the
# agent flies them, the coordinator prices them, the dashboard draws them).
add_library(tcf_motion_model kinematics.cpp neighbourhood.cpp task_path.cpp
            task_path_environment.cpp)
target_include_directories(tcf_motion_model PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_motion_model PUBLIC tcf_environment tcf_scenario tcf_geometry tcf_core
                      Eigen3::Eigen)
