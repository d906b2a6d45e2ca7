find_package(nlohmann_json REQUIRED)
cairn_process(bench-planner SOURCES bench_planner.cpp planning_times.cpp baseline_astar.cpp route_deviation.cpp
  DEPS cairn::planner_messages cairn::planner_world_grid cairn::sim nlohmann_json::nlohmann_json CLI11::CLI11)
