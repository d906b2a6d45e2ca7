#pragma once

// Writes a 2D pose graph with landmarks as standard g2o: VERTEX_SE2 and EDGE_SE2 as
// pose_graph_writer.h, then VERTEX_XY id x y and EDGE_SE2_XY pose lm x y I11 I12 I22 (full
// information, upper triangle), in %.17g.

#include <string>

#include "io/landmark_graph.h"

namespace cairn::io {

// Throws std::runtime_error naming the file when it cannot be written.
void writeLandmarkG2o(const std::string& path, const LandmarkGraph& graph);

}  // namespace cairn::io
