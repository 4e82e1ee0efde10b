# What more than one process needs of perception (thesis 4.3), without OpenCV or apriltag:
# the camera model (the sim renders with it, the agent localises with it), the raw and
# filtered POI estimates with their fusion (agent and coordinator), matching against ground
# truth, and the report's `pois` and ground-truth I/O (sim, coordinator, tcf).
add_library(tcf_perception_common camera_model.cpp poi_estimate.cpp matching.cpp poi_report.cpp)
target_include_directories(tcf_perception_common PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_perception_common PUBLIC tcf_scenario tcf_geometry tcf_core Eigen3::Eigen
                      nlohmann_json::nlohmann_json PRIVATE yaml-cpp)

# The POI types to and from their DDS messages (agent and coordinator): apart, so that
# tcf_perception_common needs no IDL.
add_library(tcf_poi_messages poi_messages.cpp)
target_include_directories(tcf_poi_messages PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_poi_messages PUBLIC tcf_perception_common tcf_idl)
