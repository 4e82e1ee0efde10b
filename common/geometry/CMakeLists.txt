# Geometry and frames: homogeneous transforms of thesis eq. 4.1-4.4 (Eigen, no DDS).
add_library(tcf_geometry transforms.cpp)
target_include_directories(tcf_geometry PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_geometry PUBLIC Eigen3::Eigen)
