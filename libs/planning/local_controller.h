#pragma once

// Local controllers turn the global path and the live scan into a velocity command.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/options.h"
#include "core/pose2.h"
#include "planning/path_tracker.h"
#include "planning/potential_field_options.h"
#include "planning/pure_pursuit_options.h"
#include "planning/velocity_limiter.h"

namespace cairn::planning {

struct ControlInput {
  double t_s = 0.0;
  Pose2 T_map_base;
  const PathTracker* path = nullptr;            // progress already updated to T_map_base
  std::vector<Eigen::Vector2d> obstacles_base;  // live scan points in base_link
};

class LocalController {
 public:
  virtual ~LocalController() = default;
  // The unlimited command; the caller applies speed and acceleration limits.
  virtual Twist compute(const ControlInput& input) = 0;
  // True once when the controller is stuck and wants a new global path.
  virtual bool takeReplanRequest() { return false; }
  // Forget per-path state (a new path or goal).
  virtual void reset() {}
};

struct LocalControllerOptions {
  std::string controller = "potential_field";  // or "pure_pursuit"
  VelocityLimits limits;
  PotentialFieldOptions potential_field;
  PurePursuitOptions pure_pursuit;
  template <class V> void visit(V& v) {
    v("controller", controller, options::OneOf{"potential_field", "pure_pursuit"});
    v("limits", limits);
    v("potential_field", potential_field);
    v("pure_pursuit", pure_pursuit);
  }
};

std::unique_ptr<LocalController> makeLocalController(const LocalControllerOptions& options);

// Distance from the base to the nearest obstacle point (infinity when none).
double nearestObstacle(const std::vector<Eigen::Vector2d>& obstacles_base);

}  // namespace cairn::planning
