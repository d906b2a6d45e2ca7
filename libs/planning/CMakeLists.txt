find_package(ompl REQUIRED)
# OMPL_LIBRARIES also lists Boost's unversioned .so files, which need the -dev packages;
# libompl.so carries its own runtime dependencies, so it alone is enough to link.
list(GET OMPL_LIBRARIES 0 CAIRN_OMPL_LIBRARY)
# Navigation without any bus: costmap, global planners (OMPL RRT-Connect, grid A*),
# local controllers (potential field, regulated pure pursuit), the navigator and the
# command mux (teleop over the planner).
cairn_library(planning
  SOURCES occupancy_grid.cpp costmap.cpp global_planner.cpp astar_planner.cpp rrt_connect_planner.cpp
          path_smoothing.cpp path_tracker.cpp velocity_limiter.cpp stuck_detector.cpp
          potential_field_controller.cpp pure_pursuit_controller.cpp local_controller.cpp
          scan_points.cpp segment_raster.cpp sonar_guard.cpp navigator.cpp cmd_mux.cpp
  DEPS cairn::core cairn::io ${CAIRN_OMPL_LIBRARY})
target_include_directories(cairn_planning SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
cairn_tests(planning
  SOURCES costmap_test.cpp occupancy_grid_test.cpp global_planner_test.cpp path_smoothing_test.cpp
          path_tracker_test.cpp velocity_limiter_test.cpp local_controller_test.cpp
          segment_raster_test.cpp sonar_guard_test.cpp navigator_test.cpp cmd_mux_test.cpp
  DEPS cairn::planning)
