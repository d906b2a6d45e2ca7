#pragma once

// Nearest-neighbour data association under a Mahalanobis gate, shared by EKF-SLAM and each
// FastSLAM particle: candidates are taken in increasing distance, each observation and each
// landmark at most once (two returns of one scan never come from one pole).

#include <cstdint>
#include <limits>
#include <vector>

#include "landmarks/landmark_slam_options.h"

namespace cairn::landmarks {

struct AssociationCandidate {
  int observation = 0;
  int landmark = 0;
  double d2 = 0.0;  // squared Mahalanobis distance of the innovation
};

enum class AssociationKind { kLandmark, kNew, kAmbiguous };

struct Association {
  AssociationKind kind = AssociationKind::kAmbiguous;
  int landmark = -1;  // for kLandmark
  double d2 = std::numeric_limits<double>::infinity();
};

// `candidates` holds every (observation, landmark) pair considered; pairs beyond the gate are
// ignored. An observation left without a landmark is new when no candidate of it came within
// new_landmark_chi2, ambiguous otherwise.
std::vector<Association> associate(int num_observations, std::vector<AssociationCandidate> candidates,
                                   const AssociationOptions& options);

}  // namespace cairn::landmarks

namespace cairn::landmarks {

// Association by identity: an observation goes to the landmark created with its id (-1 ids
// never match), or starts a new one.
std::vector<Association> associateByIds(const std::vector<int64_t>& observation_ids,
                                        const std::vector<int64_t>& landmark_ids);

}  // namespace cairn::landmarks
