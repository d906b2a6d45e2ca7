#pragma once

// Reads 2D pose graphs with point landmarks:
//   iSAM  ODOMETRY|EDGE2 i j dx dy dth  R11 R12 R13 R22 R23 R33
//         LANDMARK pose lm x y  R11 R12 R22          (R: upper-triangular square-root
//                                                   information, information = R^T R)
//   g2o   VERTEX_SE2 id x y th;  VERTEX_XY id x y
//         EDGE_SE2 i j dx dy dth  I11 I12 I13 I22 I23 I33
//         EDGE_SE2_XY|LANDMARK2 pose lm x y  I11 I12 I22
// LANDMARK2 is the tag of CPL-SLAM's victoriaPark.g2o, which is the iSAM file with its tags
// renamed: its trailing columns are iSAM square roots, so read it with sqrt_information.
// Other record types are skipped and counted; lines that do not parse, and information
// matrices that are not positive definite, are skipped as "bad <TAG> line" with their line.

#include <optional>
#include <string>

#include "io/landmark_graph.h"
#include "io/skips.h"

namespace cairn::io {

enum class LandmarkGraphFormat { kIsam, kG2o };

// .txt -> iSAM, .g2o -> g2o, anything else -> nullopt.
std::optional<LandmarkGraphFormat> landmarkGraphFormatFromPath(const std::string& path);

struct LandmarkGraphReadResult {
  LandmarkGraph graph;
  Skips skips;
};

// sqrt_information: the g2o file's trailing columns are square roots R (information R^T R),
// as iSAM writes them; iSAM files are always read so. Throws std::runtime_error naming the
// file when it cannot be opened.
LandmarkGraphReadResult readLandmarkGraph(const std::string& path, LandmarkGraphFormat format,
                                          bool sqrt_information = false);

}  // namespace cairn::io
