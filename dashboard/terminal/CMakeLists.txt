# The dashboard's terminal view: an 80x24 refreshing table (with a character map beside it on
# wide screens), plain lines for logs.
add_library(tcf_dashboard_terminal terminal_map.cpp terminal_view.cpp)
target_include_directories(tcf_dashboard_terminal PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_dashboard_terminal PUBLIC tcf_dashboard_state PRIVATE tcf_geometry fmt::fmt)
