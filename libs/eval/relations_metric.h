#pragma once

// The relative-pose metric of Kuemmerle et al. 2009, "On measuring the accuracy of SLAM
// algorithms": for each relation (t1, t2, T_1_2), the estimate inv(X(t1)) * X(t2) is
// compared with T_1_2; the translational error is the norm of the translation
// difference (m), the rotational error |wrap(dyaw_est - dyaw_rel)| (reported in deg).

#include <vector>

#include "eval/error_stats.h"
#include "eval/trajectory_lookup.h"
#include "io/relations_reader.h"

namespace cairn::eval {

struct RelationsResult {
  ErrorStats translation_m;
  ErrorStats translation_sq_m2;
  ErrorStats rotation_deg;
  ErrorStats rotation_sq_deg2;
  size_t used = 0;
  size_t missing = 0;  // relations with a stamp that has no pose within the tolerance
};

RelationsResult evaluateRelations(const io::Trajectory& trajectory, const std::vector<io::Relation>& relations,
                                  const LookupOptions& lookup);

}  // namespace cairn::eval
