#include "eval/ate.h"

#include <cmath>

#include "core/angles.h"

namespace cairn::eval {

Pose2 alignSE2(const std::vector<Eigen::Vector2d>& points_a, const std::vector<Eigen::Vector2d>& points_b) {
  Eigen::Vector2d mean_a = Eigen::Vector2d::Zero(), mean_b = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < points_a.size(); ++i) {
    mean_a += points_a[i];
    mean_b += points_b[i];
  }
  if (points_a.empty()) return Pose2();
  mean_a /= static_cast<double>(points_a.size());
  mean_b /= static_cast<double>(points_b.size());
  double dot = 0, cross = 0;
  for (size_t i = 0; i < points_a.size(); ++i) {
    const Eigen::Vector2d a = points_a[i] - mean_a, b = points_b[i] - mean_b;
    dot += b.dot(a);
    cross += b.x() * a.y() - b.y() * a.x();
  }
  const double yaw = std::atan2(cross, dot);
  const Eigen::Vector2d t = mean_a - Pose2(0, 0, yaw).rotation() * mean_b;
  return Pose2(t, yaw);
}

AteResult evaluateAte(const io::Trajectory& estimate, const io::Trajectory& ground_truth, const LookupOptions& lookup) {
  AteResult result;
  std::vector<Eigen::Vector2d> gt_points, est_points;
  std::vector<Pose2> gt_poses, est_poses;
  for (const auto& [utime, pose] : estimate) {
    const auto gt = poseAt(ground_truth, utime, lookup);
    if (!gt) {
      ++result.missing;
      continue;
    }
    gt_poses.push_back(*gt);
    est_poses.push_back(pose);
    gt_points.push_back(gt->translation());
    est_points.push_back(pose.translation());
  }
  result.used = gt_poses.size();
  if (result.used == 0) return result;
  result.T_gt_est = alignSE2(gt_points, est_points);
  std::vector<double> errors;
  double sum_sq = 0, sum_rot_sq = 0;
  for (size_t i = 0; i < gt_poses.size(); ++i) {
    const Pose2 aligned = result.T_gt_est * est_poses[i];
    const double e = (aligned.translation() - gt_poses[i].translation()).norm();
    const double e_rot = radToDeg(angleDiff(aligned.yaw(), gt_poses[i].yaw()));
    errors.push_back(e);
    sum_sq += e * e;
    sum_rot_sq += e_rot * e_rot;
  }
  result.translation_m = errorStats(errors);
  result.rmse_m = std::sqrt(sum_sq / static_cast<double>(result.used));
  result.rmse_rot_deg = std::sqrt(sum_rot_sq / static_cast<double>(result.used));
  return result;
}

}  // namespace cairn::eval
