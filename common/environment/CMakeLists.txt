# Environment geometry and global planning: which obstacles block which robot
# class, inflated outlines, grid maps as rectangles, the visibility-graph planner, all-pairs
# path costs, and the environment checks of a scenario (no DDS).
add_library(tcf_environment robot_class.cpp inflate.cpp grid_polygons.cpp edge_index.cpp free_intervals.cpp
            obstacle_set.cpp visibility_graph.cpp path_planner.cpp path_cost_table.cpp
            environment_validate.cpp)
target_include_directories(tcf_environment PUBLIC ${TCF_SOURCE_DIR})
target_link_libraries(tcf_environment PUBLIC tcf_scenario tcf_geometry Eigen3::Eigen
                      PRIVATE Threads::Threads fmt::fmt)
set_property(GLOBAL APPEND PROPERTY TCF_CLI_LIBS tcf_environment)
