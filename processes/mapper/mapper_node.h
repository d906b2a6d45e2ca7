#pragma once

#include <string>

#include "bus/runtime.h"
#include "mapper_options.h"

namespace cairn::mapper {

// Files written at shutdown; empty paths are skipped.
struct Outputs {
  std::string trajectory_tum;  // the optimised pose at every scan stamp
  // The frame whose poses trajectory_tum holds: "base" (base_link) or "lidar" (base_link
  // composed with process.lidar_mount_xyyaw, the frame benchmark relations such as
  // Kuemmerle et al.'s are given in).
  std::string trajectory_frame = "base";
  std::string map_yaml;        // map_server PGM+YAML
  std::string state;           // the full state (msgpack, mapping/map_state.h; graph SLAM only)
  std::string constraints;     // the pose-graph constraints, one text line each (graph SLAM only)
  // > 0: `state` is also written every this many seconds of bus time (wall time live, log
  // time offline), atomically, so that a killed mapper loses at most this much mapping.
  double checkpoint_every_s = 0.0;
};

// Wires the mapper the options name (slam::makeMapper: graph SLAM or the particle filter) to
// the bus: odometry and scans in; POSE_MAP (every scan), MAP, TRAJECTORY and SLAM_STATUS out
// (the particle filter's N_eff, particles and resamples too). At shutdown it runs the final
// optimisation, publishes the final map and trajectory, and writes `outputs` (the state and
// the constraints need a mapper that keeps a state: options::Error otherwise).
// With `load_state`, mapping continues from that saved state (its SLAM options win over the
// config's, except run_in_background); scans up to its last one are skipped. When
// `load_state` is `outputs.state` and does not exist yet, mapping starts fresh (a restarted
// mapper resumes from its own checkpoints). A state that does not load, or another
// `load_state` that does not exist, throws options::Error naming the file and the reason.
void attachMapper(bus::Runtime& rt, MapperProcessOptions options, const Outputs& outputs,
                  const std::string& load_state = "");

}  // namespace cairn::mapper
