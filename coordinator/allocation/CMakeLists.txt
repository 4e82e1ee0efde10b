# Task allocation of thesis Chapter 3 (no DDS): problem tables, solution evaluation and
# checks, GrdTA / HCTA / GenTA / GrdHCTA / GrdGenTA, the allocate() facade, TSPLIB import.
file(GLOB allocation_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tcf_allocation ${allocation_sources})
target_include_directories(tcf_allocation PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_allocation PUBLIC tcf_scenario tcf_core tcf_environment
                      tcf_motion_model)
set_property(GLOBAL APPEND PROPERTY TCF_CLI_LIBS tcf_allocation)
