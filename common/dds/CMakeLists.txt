# Small C++ RAII layer over the Cyclone DDS C API: participant (with the project's
# loopback configuration), typed topics / readers / writers, waitsets, QoS presets, the
# topic-name table, process logging and stop handling.
add_library(tcf_dds arrival_gate.cpp client_config.cpp host_check.cpp log.cpp matched.cpp sample_check.cpp participant.cpp process.cpp qos.cpp shutdown.cpp topic_names.cpp
                    waitset.cpp)
target_include_directories(tcf_dds PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_dds PUBLIC tcf_core tcf_scenario tcf_idl CycloneDDS::ddsc fmt::fmt
                               CLI11::CLI11)
