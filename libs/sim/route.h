#pragma once

// A scripted route: pure-pursuit driving through a list of waypoints, optionally as a
// closed loop driven a number of times.

#include <vector>

#include "core/options.h"
#include "core/pose2.h"

namespace cairn::sim {

struct RouteOptions {
  std::vector<std::vector<double>> waypoints_xy_m;  // empty: stand still unless commanded
  bool closed = true;                               // drive back to the first waypoint
  int laps = 1;
  double speed_mps = 0.5;
  double lookahead_m = 0.6;
  double max_yaw_rate_radps = 1.0;
  template <class V> void visit(V& v) {
    v("waypoints_xy_m", waypoints_xy_m);
    v("closed", closed);
    v("laps", laps, options::Range(1, 1000));
    v("speed_mps", speed_mps, options::Range(0.0, 10.0));
    v("lookahead_m", lookahead_m, options::Range(0.05, 10.0));
    v("max_yaw_rate_radps", max_yaw_rate_radps, options::Range(0.01, 10.0));
  }
  bool isValid(std::string* error) const {
    for (const auto& w : waypoints_xy_m) {
      if (w.size() != 2) {
        *error = "each waypoint is [x, y]";
        return false;
      }
    }
    return true;
  }
};

struct VelocityCommand {
  double vx_mps = 0.0;
  double yaw_rate_radps = 0.0;
};

class RouteFollower {
 public:
  explicit RouteFollower(RouteOptions options);
  VelocityCommand command(const Pose2& T_world_base);
  bool done() const { return done_; }
  int lap() const { return lap_; }

 private:
  Eigen::Vector2d waypoint(size_t i) const;
  size_t numSegments() const;

  RouteOptions options_;
  size_t segment_ = 0;  // segment from waypoint i to i+1 (wrapping when closed)
  int lap_ = 0;
  bool done_ = false;
};

}  // namespace cairn::sim
