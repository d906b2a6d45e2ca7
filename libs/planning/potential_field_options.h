#pragma once

#include <string>

#include "core/options.h"

namespace cairn::planning {

struct StuckOptions {
  double window_s = 4.0;          // progress is judged over this long
  double min_progress_m = 0.15;   // less progress towards the goal than this is stuck
  std::string escape = "virtual_obstacle";  // "random_walk", "virtual_obstacle" or "replan"
  double escape_duration_s = 2.0;           // of a random walk
  // After this many random walks or virtual obstacles on one path without getting
  // unstuck, hand back to the global planner (0: never).
  int escalate_after = 2;
  int seed = 1;
  template <class V> void visit(V& v) {
    v("window_s", window_s, options::Range(0.1, 600.0));
    v("min_progress_m", min_progress_m, options::Range(0.0, 10.0));
    v("escape", escape, options::OneOf{"random_walk", "virtual_obstacle", "replan"});
    v("escape_duration_s", escape_duration_s, options::Range(0.1, 60.0));
    v("escalate_after", escalate_after, options::Range(0, 1000));
    v("seed", seed, options::AtLeast(0));
  }
};

struct PotentialFieldOptions {
  double lookahead_m = 0.6;            // attraction point ahead on the global path
  double attraction_gain = 1.0;
  double repulsion_gain = 0.05;
  double influence_distance_m = 0.6;   // obstacles farther than this do not repel
  double heading_gain = 2.5;           // yaw rate per radian of heading error
  double rotate_in_place_rad = 1.0;    // turn on the spot beyond this heading error
  double approach_distance_m = 0.5;    // slow down this close to the goal
  double virtual_obstacle_radius_m = 0.5;
  StuckOptions stuck;
  template <class V> void visit(V& v) {
    v("lookahead_m", lookahead_m, options::Range(0.05, 10.0));
    v("attraction_gain", attraction_gain, options::Range(0.0, 100.0));
    v("repulsion_gain", repulsion_gain, options::Range(0.0, 100.0));
    v("influence_distance_m", influence_distance_m, options::Range(0.01, 10.0));
    v("heading_gain", heading_gain, options::Range(0.0, 100.0));
    v("rotate_in_place_rad", rotate_in_place_rad, options::Range(0.0, 3.2));
    v("approach_distance_m", approach_distance_m, options::Range(0.01, 10.0));
    v("virtual_obstacle_radius_m", virtual_obstacle_radius_m, options::Range(0.01, 10.0));
    v("stuck", stuck);
  }
};

}  // namespace cairn::planning
