# The dashboard's terminal view: an 80x24 refreshing table, plain lines for logs.
add_library(tcf_dashboard_terminal terminal_view.cpp)
target_include_directories(tcf_dashboard_terminal PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_dashboard_terminal PUBLIC tcf_dashboard_state PRIVATE fmt::fmt)
