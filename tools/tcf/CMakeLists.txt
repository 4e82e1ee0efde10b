# The tcf CLI: main.cpp plus every cmd_*.cpp in this folder (each registers itself).
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(tcf main.cpp ${command_sources})
target_include_directories(tcf PRIVATE ${TCF_SOURCE_DIR})
# A unity build like the other main-job targets: each cmd_*.cpp keeps its setup() and
# registered in its own namespace (tcf::cli::cmd_<name>), so the files can share a translation
# unit; each file otherwise parses CLI11 + nlohmann_json + fmt on its own (~9 s CPU). main.cpp
# sets the sub-commands up in the order of the files' names, whatever order the batches'
# static initialisers run in (the linker's). (A precompiled header saved only 2.7 of 15.9 s
# CPU per file, as most of it is CLI11's inline code generated at -O3, and ccache does not
# cache compilations with a PCH by default.)
target_link_libraries(tcf PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt tcf_core
                          tcf_dds)  # tcf_dds: `tcf request` talks to a running coordinator
# A module offers its library to the CLI with
#   set_property(GLOBAL APPEND PROPERTY TCF_CLI_LIBS <target>)
# in its own CMakeLists.txt (modules are configured before this folder).
get_property(cli_libs GLOBAL PROPERTY TCF_CLI_LIBS)
target_link_libraries(tcf PRIVATE ${cli_libs})
