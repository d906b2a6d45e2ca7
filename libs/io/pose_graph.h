#pragma once

// A 2D pose graph as the g2o, TORO and iSAM files describe it.

#include <cstdint>
#include <map>
#include <vector>

#include <Eigen/Core>

#include "core/pose2.h"

namespace cairn::io {

struct PoseGraphEdge {
  int64_t from = 0;
  int64_t to = 0;
  Pose2 T_from_to;               // the pose of `to` in the frame of `from`
  Eigen::Matrix3d information;   // over (x, y, yaw), always the full information matrix
};

struct PoseGraph {
  std::map<int64_t, Pose2> vertices;  // initial guesses; empty for edges-only files
  std::vector<PoseGraphEdge> edges;
};

}  // namespace cairn::io
