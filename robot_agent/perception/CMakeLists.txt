# Perception (thesis 4.3, no DDS): camera model, AprilTag detection, POI localisation,
# filtering, evaluation; and an offline aerial-observation harness.

# Camera geometry only (Eigen): shared with the sim's renderer (sim/camera).
add_library(tcf_camera_geometry camera_model.cpp)
target_include_directories(tcf_camera_geometry PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_camera_geometry PUBLIC tcf_geometry tcf_core Eigen3::Eigen)

add_library(tcf_perception tag_detector.cpp localization.cpp kmeans.cpp poi_estimate.cpp
            matching.cpp poi_localizer.cpp poi_report.cpp camera_library.cpp pose_noise.cpp)
target_include_directories(tcf_perception PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_perception PUBLIC tcf_camera_geometry tcf_core opencv_core
                      opencv_calib3d nlohmann_json::nlohmann_json PRIVATE PkgConfig::APRILTAG yaml-cpp)
set_property(GLOBAL APPEND PROPERTY TCF_CLI_LIBS tcf_perception)

# Offline aerial observation (renderer + localizer over a trajectory), for tests and
# benchmarks before the DDS fleet exists.
add_library(tcf_perception_harness harness/synthetic_flight.cpp harness/aerial_observation.cpp
            harness/offline_run.cpp)
target_include_directories(tcf_perception_harness PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_perception_harness PUBLIC tcf_perception tcf_sim_camera tcf_motion
                      tcf_scenario)
