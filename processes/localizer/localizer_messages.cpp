#include "localizer_messages.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "bus/msg_conversion.h"

namespace cairn::localizer {

cairn::pose2_stamped_t toPoseMsg(const localization::LocalizationEstimate& estimate) {
  cairn::pose2_stamped_t msg = bus::toStampedMsg(estimate.utime, "map", "base_link", estimate.T_map_base);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) msg.covariance[3 * r + c] = estimate.covariance(r, c);
  }
  return msg;
}

cairn::pose2_stamped_t toCorrectionMsg(const localization::LocalizationEstimate& estimate) {
  return bus::toStampedMsg(estimate.utime, "map", "odom", estimate.T_map_odom);
}

cairn::localization_status_t toStatusMsg(Utime utime, const std::string& algorithm, const std::string& state,
                                         const localization::LocalizerStatus& status,
                                         const localization::LocalizationEstimate& estimate) {
  cairn::localization_status_t msg;
  msg.utime = utime;
  msg.algorithm = algorithm;
  msg.state = state;
  msg.problem = status.last_problem;
  msg.lost = status.lost;
  msg.stale = estimate.stale;
  msg.num_particles = status.num_particles;
  msg.score = status.score;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> xy(estimate.covariance.topLeftCorner<2, 2>());
  msg.position_std_m = std::sqrt(std::max(0.0, xy.eigenvalues().maxCoeff()));
  msg.yaw_std_rad = std::sqrt(std::max(0.0, estimate.covariance(2, 2)));
  msg.num_scans = status.num_scans;
  msg.num_updates = status.num_updates;
  msg.num_bad_scans = status.num_bad_scans;
  msg.num_rejected_initial_poses = status.num_rejected_initial_poses;
  msg.num_recoveries = status.num_recoveries;
  msg.num_random_particles = status.num_random_particles;
  return msg;
}

Eigen::Matrix3d initialCovariance(const cairn::pose2_stamped_t& msg, const Eigen::Vector3d& default_sigma) {
  Eigen::Matrix3d covariance;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) covariance(r, c) = msg.covariance[3 * r + c];
  }
  if (covariance.isZero(0.0)) return default_sigma.cwiseAbs2().asDiagonal();
  return covariance;
}

}  // namespace cairn::localizer
