# The UAV agent's perception (thesis 4.3, no DDS): AprilTag detection, POI localisation,
# k-means, the localiser facade, camera calibrations, pose error; over the camera model and
# POI types of common/perception.
add_library(tcf_perception tag_detector.cpp localization.cpp kmeans.cpp poi_localizer.cpp
            camera_library.cpp pose_noise.cpp undistortion.cpp)
target_include_directories(tcf_perception PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_perception PUBLIC tcf_perception_common tcf_core opencv_core
                      opencv_calib3d nlohmann_json::nlohmann_json PRIVATE PkgConfig::APRILTAG yaml-cpp)
set_property(GLOBAL APPEND PROPERTY TCF_CLI_LIBS tcf_perception)
