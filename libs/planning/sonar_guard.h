#pragma once

// Sonar as the lidar's backup: glass, low obstacles and black surfaces return no light
// but do return sound. An echo the lidar cannot explain (no scan point in that sonar's
// cone at or before the echo's range) is an obstacle only the sonar sees: the guard
// slows the robot when one lies ahead within slow_distance_m and stops it within
// stop_distance_m, and hands such echoes to the costmap so that the path is replanned
// around them. Echoes older than timeout_s are ignored (sonar is a backup, not required).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/options.h"
#include "planning/velocity_limiter.h"

namespace cairn::planning {

struct SonarEcho {
  Eigen::Vector2d p_base_sensor;  // where the sensor sits on the robot
  double angle_rad = 0.0;         // its axis in base_link
  double fov_rad = 0.0;           // full opening of its cone
  double range_m = 0.0;           // the nearest echo (infinity: none)
};

struct SonarGuardOptions {
  bool enabled = true;
  double stop_distance_m = 0.25;   // from the robot's edge to an echo only the sonar sees
  double slow_distance_m = 1.0;    // speed scales down linearly from here to the stop distance
  double lidar_margin_m = 0.2;     // a scan point this far beyond the echo still explains it
  double corridor_margin_m = 0.1;  // echoes beside the robot's swept width plus this do not slow it
  double timeout_s = 0.5;
  template <class V> void visit(V& v) {
    v("enabled", enabled);
    v("stop_distance_m", stop_distance_m, options::Range(0.0, 10.0));
    v("slow_distance_m", slow_distance_m, options::Range(0.0, 20.0));
    v("lidar_margin_m", lidar_margin_m, options::Range(0.0, 5.0));
    v("corridor_margin_m", corridor_margin_m, options::Range(0.0, 5.0));
    v("timeout_s", timeout_s, options::Range(0.01, 60.0));
  }
  bool isValid(std::string* error) const {
    if (slow_distance_m < stop_distance_m) {
      if (error) *error = "slow_distance_m must be at least stop_distance_m";
      return false;
    }
    return true;
  }
};

class SonarGuard {
 public:
  SonarGuard(const SonarGuardOptions& options, double robot_radius_m);

  void setEchoes(std::vector<SonarEcho> echoes, double t_s);
  // The echoes of the last reading (if fresh at t_s) that no scan point explains, as
  // points in base_link.
  std::vector<Eigen::Vector2d> unseen(const std::vector<Eigen::Vector2d>& scan_base, double t_s) const;
  // The command with its forward (or backward) speed scaled for the unseen echoes in
  // the direction of travel; the reason when it was reduced.
  Twist limit(const Twist& cmd, const std::vector<Eigen::Vector2d>& unseen_base, std::string* reason) const;

 private:
  SonarGuardOptions options_;
  double robot_radius_m_;
  std::vector<SonarEcho> echoes_;
  double t_s_ = -1e18;
};

}  // namespace cairn::planning
