// Planner benchmark on the bundled world: planning time (median, p95) of RRT-Connect
// and A* over random start/goal pairs with success rate and path length ratio, and the
// navigation-deviation study: the simulator's route driven at 0.1..0.5 m/s, max and
// mean ground-truth distance to the planned path.
//   build/bin/cairn-bench-planner [--planner configs/planner.yaml] [--sim configs/sim.yaml]
//                                 [--pairs 100] [--json build/bench/planner.json]

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "planner_process_options.h"
#include "planning_times.h"
#include "route_deviation.h"
#include "sim/simulator.h"
#include "world_grid.h"

namespace {

// The published improved-method figures (max deviation, m) at 0.1..0.5 m/s.
const double kReference[] = {0.06, 0.09, 0.14, 0.17, 0.17};

std::string fixed(double value, int digits) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cairn planner benchmark"};
  std::string planner_config = "configs/planner.yaml", sim_config = "configs/sim.yaml";
  std::string json_path = "build/bench/planner.json";
  int pairs = 100;
  std::vector<std::string> controllers{"potential_field", "pure_pursuit"};
  app.add_option("--planner", planner_config)->check(CLI::ExistingFile);
  app.add_option("--sim", sim_config)->check(CLI::ExistingFile);
  app.add_option("--pairs", pairs)->check(CLI::Range(1, 100000));
  app.add_option("--controllers", controllers);
  // 0: each leg is planned once (replanned only on deviation or a blocked path), so the
  // deviation is measured against the path as first planned.
  double replan_period_s = 0.0;
  app.add_option("--replan-period", replan_period_s, "periodic replanning in the deviation study (s, 0 off)");
  app.add_option("--json", json_path);
  bool skip_deviation = false;
  app.add_flag("--skip-deviation", skip_deviation, "planning times only");
  CLI11_PARSE(app, argc, argv);

  const auto planner = cairn::options::loadFile<cairn::planner::PlannerProcessOptions>(planner_config);
  const auto sim_options = cairn::options::loadFile<cairn::sim::SimOptions>(sim_config);
  const auto world = cairn::sim::loadWorld(sim_options.world);
  const auto grid = cairn::planner_test::worldGrid(sim_options.world.segments_file, Eigen::Vector2d::Zero());
  const cairn::planning::Costmap costmap(grid, planner.navigator.costmap);

  nlohmann::json json;
  const Eigen::Vector2d inside(sim_options.initial_pose_xyyaw.x, sim_options.initial_pose_xyyaw.y);
  json["planning"] = cairn::bench::planningTimes(costmap, planner.navigator.global_planner, inside, pairs, 1);
  const auto& p = json["planning"];
  std::cout << "## Global planning, " << pairs << " random pairs in the free space of " << sim_options.world.segments_file << " ("
            << grid.width << " x " << grid.height << " cells of " << grid.resolution_m << " m)\n\n"
            << "| planner | median ms | p95 ms | max ms | success | length / A* (median, p95) | cells expanded (median) |\n"
            << "|---|---|---|---|---|---|---|\n";
  for (const auto& name : p["rows"]) {
    const auto& r = p[name.get<std::string>()];
    std::cout << "| " << name.get<std::string>() << " | " << fixed(r["median_ms"], 2) << " | " << fixed(r["p95_ms"], 2)
              << " | " << fixed(r["max_ms"], 2) << " | " << fixed(100.0 * r["success_rate"].get<double>(), 0) << " % | "
              << fixed(r["length_ratio_to_astar_median"], 3) << ", " << fixed(r["length_ratio_to_astar_p95"], 3) << " | "
              << (r.contains("expansions_median") ? fixed(r["expansions_median"], 0) : std::string()) << " |\n";
  }
  std::cout << "\nA* over its same-run baseline (the A* before optimisation): " << fixed(p["astar_speedup_median"], 2)
            << "x faster at the median, " << fixed(p["astar_speedup_p95"], 2) << "x at p95. A* paths: median "
            << fixed(p["astar"]["path_length_m_median"], 1) << " m, longest " << fixed(p["astar"]["path_length_m_max"], 1)
            << " m\n";

  std::cout << "\n## Route deviation (ground truth to planned path), " << sim_config << " route, one lap, periodic replanning " << (replan_period_s > 0 ? fixed(replan_period_s, 1) + " s" : std::string("off")) << "\n\n"
            << "| controller | speed m/s | max dev m | mean dev m | reference max m | goals | collisions | sim s |\n"
            << "|---|---|---|---|---|---|---|---|\n";
  if (skip_deviation) controllers.clear();
  for (const std::string& controller : controllers) {
    auto options = planner.navigator;
    options.local_planner.controller = controller;
    options.replan.period_s = replan_period_s;
    for (int i = 0; i < 5; ++i) {
      const double speed = 0.1 * (i + 1);
      auto row = cairn::bench::routeDeviation(sim_options, world, grid, options, speed);
      row["controller"] = controller;
      row["replan_period_s"] = replan_period_s;
      row["reference_max_deviation_m"] = kReference[i];
      std::cout << "| " << controller << " | " << fixed(speed, 1) << " | " << fixed(row["max_deviation_m"], 3) << " | "
                << fixed(row["mean_deviation_m"], 3) << " | " << kReference[i] << " | " << row["goals_reached"] << "/"
                << row["goals"] << " | " << row["collisions"] << " | " << fixed(row["sim_time_s"], 0) << " |" << std::endl;
      json["deviation"].push_back(row);
    }
  }
  std::filesystem::create_directories(std::filesystem::path(json_path).parent_path());
  std::ofstream(json_path) << json.dump(2) << "\n";
}
