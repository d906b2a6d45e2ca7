#pragma once

// Writes a 2D pose graph as g2o: VERTEX_SE2 id x y th (ascending id), then
// EDGE_SE2 i j dx dy dth I11 I12 I13 I22 I23 I33 (upper triangle of the information),
// in %.17g so that readPoseGraph gives back the same doubles.

#include <string>

#include "io/pose_graph.h"

namespace cairn::io {

// Throws std::runtime_error naming the file when it cannot be written.
void writeG2o(const std::string& path, const PoseGraph& graph);

}  // namespace cairn::io
