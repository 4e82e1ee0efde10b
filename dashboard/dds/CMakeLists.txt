# The dashboard's DDS side: readers on every fleet topic, samples converted to the state
# model's plain messages. Subscriber only: no writer is ever created here.
add_library(tcf_dashboard_dds cdr.cpp convert.cpp fleet_subscriber.cpp)
target_include_directories(tcf_dashboard_dds PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_dashboard_dds PUBLIC tcf_dashboard_state tcf_dds PRIVATE fmt::fmt)
