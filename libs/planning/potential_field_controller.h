#pragma once

#include <random>
#include <vector>

#include "planning/local_controller.h"
#include "planning/stuck_detector.h"

namespace cairn::planning {

// Artificial potential field: a unit attraction towards the look-ahead point on the
// global path plus Khatib repulsion k (1/d - 1/d0) / d² from scan points within d0,
// faded within approach_distance_m of the goal so that goals next to walls are reached.
// The robot turns towards the resulting force and drives at a speed that falls with
// the heading error and the approach to the goal. When stuck it escapes by a seeded
// random walk (backing away from the nearest obstacle when that is ahead, and never
// closer than half the influence distance to one in the direction of travel), by a
// virtual obstacle left at the local minimum, or by asking for a new global path; after
// stuck.escalate_after walks or obstacles on one path it asks for a new path.
class PotentialFieldController : public LocalController {
 public:
  PotentialFieldController(const PotentialFieldOptions& options, const VelocityLimits& limits);
  Twist compute(const ControlInput& input) override;
  bool takeReplanRequest() override;
  void reset() override;

  // The force at the robot in base_link, for tests and inspection.
  Eigen::Vector2d force(const ControlInput& input) const;
  size_t virtualObstacles() const { return virtual_obstacles_map_.size(); }

 private:
  void escape(const ControlInput& input);
  Twist randomWalk(const ControlInput& input) const;

  PotentialFieldOptions options_;
  VelocityLimits limits_;
  StuckDetector stuck_;
  std::mt19937 rng_;
  std::vector<Eigen::Vector2d> virtual_obstacles_map_;
  double random_walk_until_s_ = -1.0;
  Twist random_walk_;
  bool replan_requested_ = false;
  int escapes_ = 0;  // on this path
};

}  // namespace cairn::planning
