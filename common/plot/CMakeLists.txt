# Pictures as standalone SVG (no DDS): a small SVG writer with axes, ticks, units, legends,
# markers and arrows; the plan, mission and convergence plots of `tcf plot`, and the
# environment layer (obstacles, map cells) under the plan and mission plots.
file(GLOB plot_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tcf_plot ${plot_sources})
target_include_directories(tcf_plot PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_plot PUBLIC tcf_scenario tcf_environment tcf_core Eigen3::Eigen
                      PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
set_property(GLOBAL APPEND PROPERTY TCF_CLI_LIBS tcf_plot)
