# Geometry and frames: homogeneous transforms of thesis eq. 4.1-4.4 and plane polygons
# (Eigen, no DDS).
add_library(tcf_geometry transforms.cpp polygon.cpp)
target_include_directories(tcf_geometry PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_geometry PUBLIC Eigen3::Eigen PRIVATE fmt::fmt)
