# Synthetic pinhole camera: textured ground plane, tag36h11 markers and the obstacles over
# them (no DDS).
add_library(tcf_sim_camera tag_bitmap.cpp ground_texture.cpp camera_renderer.cpp motion_blur.cpp lens_map.cpp
            roofs.cpp preview_image.cpp)
target_include_directories(tcf_sim_camera PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_sim_camera PUBLIC tcf_perception_common tcf_scenario tcf_core opencv_core
                      opencv_imgproc PRIVATE PkgConfig::APRILTAG)
