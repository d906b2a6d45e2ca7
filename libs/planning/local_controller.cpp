#include "planning/local_controller.h"

#include <algorithm>
#include <limits>

#include "core/options_check.h"
#include "planning/potential_field_controller.h"
#include "planning/pure_pursuit_controller.h"

namespace cairn::planning {

std::unique_ptr<LocalController> makeLocalController(const LocalControllerOptions& options) {
  options::check(options, "local planner options");  // options built in code are checked as a config is
  if (options.controller == "pure_pursuit") return std::make_unique<PurePursuitController>(options.pure_pursuit, options.limits);
  return std::make_unique<PotentialFieldController>(options.potential_field, options.limits);
}

double nearestObstacle(const std::vector<Eigen::Vector2d>& obstacles_base) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& o : obstacles_base) nearest = std::min(nearest, o.norm());
  return nearest;
}

}  // namespace cairn::planning
