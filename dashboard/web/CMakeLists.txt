# The dashboard's web view: HTTP on 127.0.0.1 (cpp-httplib, Debian's compiled library), one
# page whose HTML / JS / CSS live in assets/ and are compiled in, Server-Sent Events.
file(GLOB asset_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/assets/*)
list(SORT asset_files)
string(REPLACE ";" "|" asset_arg "${asset_files}")  # a list cannot pass through COMMAND
set(assets_cpp ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
add_custom_command(
  OUTPUT ${assets_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${assets_cpp} "-DASSETS=${asset_arg}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${asset_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  COMMENT "Embedding the dashboard web assets" VERBATIM)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)
add_library(tcf_dashboard_web http_address.cpp web_server.cpp ${assets_cpp})
target_include_directories(tcf_dashboard_web PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_dashboard_web PUBLIC tcf_core Threads::Threads
                      PRIVATE PkgConfig::HTTPLIB fmt::fmt)
