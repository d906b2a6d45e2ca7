#pragma once

// A 2D pose graph with point landmarks (the iSAM and g2o landmark formats): pose vertices and
// relative-pose edges as in pose_graph.h, landmark vertices and pose-to-landmark edges that
// measure the landmark's position in the pose's frame.

#include <cstdint>
#include <map>
#include <vector>

#include <Eigen/Core>

#include "io/pose_graph.h"

namespace cairn::io {

struct LandmarkEdge {
  int64_t pose = 0;
  int64_t landmark = 0;
  Eigen::Vector2d p_pose_landmark = Eigen::Vector2d::Zero();  // the landmark in the pose's frame
  Eigen::Matrix2d information = Eigen::Matrix2d::Identity();  // full information over (x, y)
};

struct LandmarkGraph {
  PoseGraph poses;
  std::map<int64_t, Eigen::Vector2d> landmarks;  // initial guesses; empty when the file has none
  std::vector<LandmarkEdge> landmark_edges;
};

}  // namespace cairn::io
