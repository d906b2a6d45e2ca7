#pragma once

#include <memory>

#include <nlohmann/json.hpp>

#include "planning/navigator_options.h"
#include "planning/occupancy_grid.h"
#include "sim/sim_options.h"
#include "sim/world.h"

namespace cairn::bench {

// Drives the simulator's route (its waypoints as a sequence of goals, one lap) with the
// navigator at max speed speed_mps, the pose from wheel odometry, and measures the
// ground-truth distance to the path being followed (max, mean), the time taken,
// goals reached and collisions.
nlohmann::json routeDeviation(const sim::SimOptions& sim_options, std::shared_ptr<const sim::World> world,
                              const planning::OccupancyGrid& grid, planning::NavigatorOptions options, double speed_mps);

}  // namespace cairn::bench
