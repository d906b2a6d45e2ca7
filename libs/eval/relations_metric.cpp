#include "eval/relations_metric.h"

#include <cmath>

#include "core/angles.h"

namespace cairn::eval {

RelationsResult evaluateRelations(const io::Trajectory& trajectory, const std::vector<io::Relation>& relations,
                                  const LookupOptions& lookup) {
  RelationsResult result;
  std::vector<double> trans, trans_sq, rot, rot_sq;
  for (const auto& relation : relations) {
    const auto X1 = poseAt(trajectory, relation.utime1, lookup);
    const auto X2 = poseAt(trajectory, relation.utime2, lookup);
    if (!X1 || !X2) {
      ++result.missing;
      continue;
    }
    const Pose2 T_1_2_est = X1->between(*X2);
    const double e_t = (T_1_2_est.translation() - relation.T_1_2.translation()).norm();
    const double e_r = radToDeg(std::abs(angleDiff(T_1_2_est.yaw(), relation.T_1_2.yaw())));
    trans.push_back(e_t);
    trans_sq.push_back(e_t * e_t);
    rot.push_back(e_r);
    rot_sq.push_back(e_r * e_r);
  }
  result.used = trans.size();
  result.translation_m = errorStats(trans);
  result.translation_sq_m2 = errorStats(trans_sq);
  result.rotation_deg = errorStats(rot);
  result.rotation_sq_deg2 = errorStats(rot_sq);
  return result;
}

}  // namespace cairn::eval
