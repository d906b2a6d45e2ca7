find_package(Ceres REQUIRED)
find_package(msgpack REQUIRED CONFIG)
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)  # header-only (libnanoflann-dev): scan_to_scan_matcher.cpp

cairn_library(mapping
  SOURCES
    range_data.cpp probability_grid.cpp ray_casting.cpp submap.cpp motion_filter.cpp
    search_window.cpp real_time_correlative_scan_matcher.cpp ceres_scan_matcher.cpp
    precomputation_grid.cpp fast_correlative_scan_matcher.cpp
    relative_pose_cost.cpp sparse_pose_adjustment.cpp
    constraint_builder.cpp pose_graph.cpp local_slam.cpp occupancy_grid.cpp mapper_interface.cpp graph_slam.cpp
    pose_graph_2d.cpp sesync_objective.cpp chordal_initialization.cpp scan_collator.cpp scan_to_scan_matcher.cpp
    map_state.cpp map_state_decode.cpp overlapping_submaps_trimmer.cpp
  DEPS cairn::core Ceres::ceres Eigen3::Eigen)
target_link_libraries(cairn_mapping PRIVATE msgpackc-cxx)  # map_state.cpp only; the header has no msgpack
target_include_directories(cairn_mapping PRIVATE ${NANOFLANN_INCLUDE_DIR})

# Test-only helpers: a line-segment world and a simulated lidar.
add_library(cairn_mapping_testing STATIC testing_world.cpp)
target_link_libraries(cairn_mapping_testing PUBLIC cairn::mapping)

cairn_tests(mapping
  SOURCES
    range_data_test.cpp probability_grid_test.cpp ray_casting_test.cpp submap_test.cpp motion_filter_test.cpp
    real_time_correlative_scan_matcher_test.cpp ceres_scan_matcher_test.cpp
    precomputation_grid_test.cpp fast_correlative_scan_matcher_test.cpp
    relative_pose_cost_test.cpp sparse_pose_adjustment_test.cpp
    local_slam_test.cpp occupancy_grid_test.cpp graph_slam_test.cpp graph_slam_options_test.cpp
    pose_graph_2d_test.cpp scan_collator_test.cpp constraint_builder_test.cpp map_state_test.cpp pose_graph_test.cpp scan_to_scan_matcher_test.cpp
    overlapping_submaps_trimmer_test.cpp
  DEPS cairn::mapping cairn_mapping_testing)
