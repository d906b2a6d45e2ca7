#pragma once

// Reads 2D pose graphs:
//   g2o   VERTEX_SE2 id x y th;  EDGE_SE2 i j dx dy dth  I11 I12 I13 I22 I23 I33
//   TORO  VERTEX2 id x y th;     EDGE2 i j dx dy dth  Ixx Ixy Iyy Itt Ixt Iyt
//   iSAM  ODOMETRY|EDGE2 i j dx dy dth  R11 R12 R13 R22 R23 R33  (square-root
//         information R, upper triangular, information = R^T R)
// Other lines (landmarks, FIX, blank) are skipped and counted; lines that do not parse,
// hold absurd values (plausibility.h) or an information matrix that is not positive
// definite are skipped as "bad TAG line" with their line number.

#include <optional>
#include <string>

#include "io/pose_graph.h"
#include "io/skips.h"

namespace cairn::io {

enum class PoseGraphFormat { kG2o, kToro, kIsam };

// From the file name: .g2o -> g2o, .graph -> TORO, anything else -> nullopt.
std::optional<PoseGraphFormat> poseGraphFormatFromPath(const std::string& path);

struct PoseGraphReadResult {
  PoseGraph graph;
  Skips skips;
};

// Throws std::runtime_error naming the file when it cannot be opened.
PoseGraphReadResult readPoseGraph(const std::string& path, PoseGraphFormat format);

}  // namespace cairn::io
