#pragma once

#include "mapping/pose_graph_2d.h"

namespace cairn::mapping {

// Chordal-relaxation initialisation (Carlone et al., ICRA 2015, in 2D): rotations as free
// 2-vectors (cos, sin) solved by weighted linear least squares on R_j = R_i R_ij with the
// first vertex anchored, projected back to angles; then translations by linear least
// squares on t_j - t_i = R_i t_ij. Weights are SE-Sync's kappa and tau. Every vertex an edge
// names must exist. False if a system is singular (e.g. a disconnected graph).
bool chordalInitialization(Graph2d* graph);

}  // namespace cairn::mapping
