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
  std::string state;           // graph SLAM's full state (msgpack, mapping/map_state.h)
  std::string constraints;     // graph SLAM's pose-graph constraints, one text line each
};

// Wires graph SLAM to the bus: odometry and scans in; POSE_MAP (every scan), MAP,
// TRAJECTORY and SLAM_STATUS out. At shutdown it runs the final optimisation, publishes
// the final map and trajectory, and writes `outputs`.
// With `load_state`, mapping continues from that saved state (its SLAM options win over the
// config's, except run_in_background); scans up to its last one are skipped. A state that
// does not load throws mapping::MapStateError naming the file and the reason.
void attachMapper(bus::Runtime& rt, MapperProcessOptions options, const Outputs& outputs,
                  const std::string& load_state = "");
// The same wiring and outputs with the particle filter (best particle's pose, map and
// trajectory; N_eff, particles and resamples in SLAM_STATUS).
void attachRbpfMapper(bus::Runtime& rt, const RbpfMapperProcessOptions& options, const Outputs& outputs);

}  // namespace cairn::mapper
