# MCAP recordings of a mission (no DDS): raw DDS samples with ros2idl schemas (the IDL text of
# idl/*.idl embedded at build time) and Foxglove views as json (FrameTransform, SceneUpdate,
# Log), UAV camera frames as JPEG (libjpeg), written in sim-step order through
# common/record's writer.
file(GLOB idl_files CONFIGURE_DEPENDS ${TCF_SOURCE_DIR}/idl/*.idl)
list(SORT idl_files)
string(REPLACE ";" "|" idl_file_list "${idl_files}")
set(idl_texts_cpp ${CMAKE_CURRENT_BINARY_DIR}/idl_texts.cpp)
add_custom_command(OUTPUT ${idl_texts_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${idl_texts_cpp} "-DFILES=${idl_file_list}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_idl.cmake
  DEPENDS ${idl_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_idl.cmake
  COMMENT "Embedding idl/*.idl for MCAP ros2idl schemas" VERBATIM)
find_package(JPEG REQUIRED)
find_package(Threads REQUIRED)
add_library(tcf_dashboard_record camera_image.cpp foxglove_json.cpp foxglove_views.cpp
                                 frame_encoder.cpp mission_recorder.cpp
                                 scene_view.cpp
                                 ${idl_texts_cpp})
target_include_directories(tcf_dashboard_record PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_dashboard_record PUBLIC tcf_record tcf_dashboard_state
                      nlohmann_json::nlohmann_json PRIVATE JPEG::JPEG fmt::fmt Threads::Threads)
