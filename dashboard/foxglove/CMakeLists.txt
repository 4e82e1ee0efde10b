# `dashboard --foxglove 127.0.0.1:PORT`: the Foxglove WebSocket protocol (foxglove.websocket.v1)
# over Debian's websocketpp on standalone asio (header-only, confined to foxglove_server.cpp),
# serving the channels of dashboard/record's FoxgloveViews live.
find_path(WEBSOCKETPP_INCLUDE_DIR websocketpp/server.hpp REQUIRED)
find_path(ASIO_INCLUDE_DIR asio.hpp REQUIRED)
add_library(tcf_dashboard_foxglove foxglove_server.cpp ws_protocol.cpp)
# websocketpp 0.8.2 does not compile as C++20 (template-id constructors); the headers the
# server includes are C++17, and its own file is kept out of unity batches.
set_source_files_properties(foxglove_server.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17"
                                                           SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(tcf_dashboard_foxglove PUBLIC ${TCF_SOURCE_DIR})
target_include_directories(tcf_dashboard_foxglove SYSTEM PRIVATE ${WEBSOCKETPP_INCLUDE_DIR}
                                                                  ${ASIO_INCLUDE_DIR})
target_link_libraries(tcf_dashboard_foxglove PUBLIC tcf_dashboard_record
                      nlohmann_json::nlohmann_json PRIVATE tcf_core Threads::Threads)
