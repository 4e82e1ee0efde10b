# Synthetic pinhole camera: textured ground plane and tag36h11 markers (no DDS).
add_library(tcf_sim_camera tag_bitmap.cpp ground_texture.cpp camera_renderer.cpp motion_blur.cpp lens_map.cpp)
target_include_directories(tcf_sim_camera PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_sim_camera PUBLIC tcf_perception_common tcf_core opencv_core
                      opencv_imgproc PRIVATE PkgConfig::APRILTAG)
