# The dashboard's DDS side: readers on every fleet topic, samples converted to the state
# model's plain messages. Subscriber only: no writer is ever created here. Also recordings:
# raw samples back to messages (replay) and messages to raw samples (synthetic recordings).
add_library(tcf_dashboard_dds camera_cdr.cpp cdr.cpp convert.cpp fleet_subscriber.cpp message_cdr.cpp
                              recorded_sample.cpp recording_reader.cpp recording_writer.cpp)
target_include_directories(tcf_dashboard_dds PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_dashboard_dds PUBLIC tcf_dashboard_state tcf_dds PRIVATE tcf_record tcf_dashboard_record fmt::fmt)
