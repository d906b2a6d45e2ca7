# The world as an occupancy grid, shared with bench/planner.
cairn_library(planner_world_grid SOURCES world_grid.cpp DEPS cairn::planning cairn::sim)
target_include_directories(cairn_planner_world_grid PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
cairn_integration_test(planner_process_test SOURCES planner_process_test.cpp
  DEPS cairn::bus cairn::planner_messages cairn::planner_world_grid NEEDS cairn-sim cairn-planner)
