#pragma once

#include "core/options.h"

namespace cairn::planning {

// Regulated pure pursuit (Macenski et al. 2023): look-ahead grows with speed; speed is
// cut on tight curvature, near obstacles and on the approach to the goal.
struct PurePursuitOptions {
  double lookahead_time_s = 1.5;
  double min_lookahead_m = 0.25;
  double max_lookahead_m = 0.9;
  double min_turn_radius_m = 0.6;        // curvature regulation starts at tighter turns
  double obstacle_slowdown_m = 0.5;      // proximity regulation within this distance
  double approach_distance_m = 0.5;
  double min_approach_speed_mps = 0.05;
  double rotate_in_place_rad = 0.8;
  double rotate_gain = 2.0;
  template <class V> void visit(V& v) {
    v("lookahead_time_s", lookahead_time_s, options::Range(0.0, 10.0));
    v("min_lookahead_m", min_lookahead_m, options::Range(0.05, 10.0));
    v("max_lookahead_m", max_lookahead_m, options::Range(0.05, 10.0));
    v("min_turn_radius_m", min_turn_radius_m, options::Range(0.0, 100.0));
    v("obstacle_slowdown_m", obstacle_slowdown_m, options::Range(0.0, 10.0));
    v("approach_distance_m", approach_distance_m, options::Range(0.01, 10.0));
    v("min_approach_speed_mps", min_approach_speed_mps, options::Range(0.0, 1.0));
    v("rotate_in_place_rad", rotate_in_place_rad, options::Range(0.0, 3.2));
    v("rotate_gain", rotate_gain, options::Range(0.0, 100.0));
  }
  bool isValid(std::string* error) const {
    if (min_lookahead_m <= max_lookahead_m) return true;
    *error = "min_lookahead_m must not exceed max_lookahead_m";
    return false;
  }
};

}  // namespace cairn::planning
