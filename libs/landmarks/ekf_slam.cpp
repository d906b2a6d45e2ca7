#include "landmarks/ekf_slam.h"

#include <cmath>

#include <Eigen/LU>

#include "core/angles.h"
#include "landmarks/data_association.h"
#include "landmarks/pose_increment.h"

namespace cairn::landmarks {

EkfSlam::EkfSlam(const LandmarkSlamOptions& options, const Pose2& T_map_base)
    : options_(options), motion_(options.motion), x_(T_map_base.vector()), P_(Eigen::Matrix3d::Zero()) {}

Pose2 EkfSlam::pose() const { return Pose2(x_(0), x_(1), x_(2)); }

void EkfSlam::predict(const Pose2& odometry_increment, double dt_s) {
  const Pose2 u = motion_.meanIncrement(odometry_increment, dt_s);
  const IncrementJacobians J = composeIncrement(pose(), u);
  const Eigen::Vector3d sigma = motion_.sigmas(u);
  const Eigen::Matrix3d Q = sigma.cwiseAbs2().asDiagonal();
  const int n = static_cast<int>(x_.size());
  P_.topLeftCorner<3, 3>() = J.F * P_.topLeftCorner<3, 3>() * J.F.transpose() + J.W * Q * J.W.transpose();
  if (n > 3) {
    P_.topRightCorner(3, n - 3) = J.F * P_.topRightCorner(3, n - 3);
    P_.bottomLeftCorner(n - 3, 3) = P_.topRightCorner(3, n - 3).transpose();
  }
  x_.head<3>() = J.pose.vector();
}

RangeBearing EkfSlam::predictObservation(const Pose2& T_base_sensor, int j, RangeBearingJacobians* H,
                                         Eigen::Matrix2d* HPHt) const {
  const RangeBearing z = observe(pose(), T_base_sensor, landmarkMean(j), H);
  const int l = at(j);
  const Eigen::Matrix<double, 2, 3> Hr = H->H_pose;
  const Eigen::Matrix2d Hl = H->H_landmark;
  const Eigen::Matrix<double, 2, 2> cross = Hr * P_.block<3, 2>(0, l) * Hl.transpose();
  *HPHt = Hr * P_.topLeftCorner<3, 3>() * Hr.transpose() + cross + cross.transpose() +
          Hl * P_.block<2, 2>(l, l) * Hl.transpose();
  return z;
}

void EkfSlam::correct(const LandmarkObservation& o, const Pose2& T_base_sensor, int j) {
  RangeBearingJacobians H;
  Eigen::Matrix2d HPHt;
  const RangeBearing predicted = predictObservation(T_base_sensor, j, &H, &HPHt);
  const int l = at(j);
  // P H^T from the two non-zero blocks of H.
  const Eigen::MatrixXd PHt = P_.leftCols<3>() * H.H_pose.transpose() + P_.middleCols<2>(l) * H.H_landmark.transpose();
  const Eigen::Matrix2d S = HPHt + o.covariance();
  const Eigen::MatrixXd K = PHt * S.inverse();
  x_ += K * innovation(o.z, predicted);
  x_(2) = wrapAngle(x_(2));
  P_ -= K * PHt.transpose();
  P_ = 0.5 * (P_ + P_.transpose()).eval();
}

void EkfSlam::addLandmark(const LandmarkObservation& o, const Pose2& T_base_sensor) {
  InverseJacobians G;
  const Eigen::Vector2d p = landmarkFrom(pose(), T_base_sensor, o.z, &G);
  const int n = static_cast<int>(x_.size());
  x_.conservativeResize(n + 2);
  x_.tail<2>() = p;
  P_.conservativeResize(n + 2, n + 2);
  const Eigen::MatrixXd cross = G.G_pose * P_.topLeftCorner(3, n);  // cov(new, everything before)
  P_.bottomLeftCorner(2, n) = cross;
  P_.topRightCorner(n, 2) = cross.transpose();
  P_.bottomRightCorner<2, 2>() = G.G_pose * P_.topLeftCorner<3, 3>() * G.G_pose.transpose() +
                                 G.G_observation * o.covariance() * G.G_observation.transpose();
  LandmarkTrack track;
  track.id = next_id_++;
  track.known_id = o.id;
  tracks_.push_back(track);
}

void EkfSlam::removeLandmarks(const std::vector<bool>& remove) {
  std::vector<int> keep = {0, 1, 2};
  std::vector<LandmarkTrack> kept;
  for (int j = 0; j < numLandmarks(); ++j) {
    if (remove[static_cast<size_t>(j)]) continue;
    keep.push_back(at(j));
    keep.push_back(at(j) + 1);
    kept.push_back(tracks_[static_cast<size_t>(j)]);
  }
  const int m = static_cast<int>(keep.size());
  Eigen::VectorXd x(m);
  Eigen::MatrixXd P(m, m);
  for (int a = 0; a < m; ++a) {
    x(a) = x_(keep[static_cast<size_t>(a)]);
    for (int b = 0; b < m; ++b) P(a, b) = P_(keep[static_cast<size_t>(a)], keep[static_cast<size_t>(b)]);
  }
  x_ = std::move(x);
  P_ = std::move(P);
  tracks_ = std::move(kept);
}

UpdateSummary EkfSlam::update(const LandmarkScan& scan) {
  UpdateSummary summary;
  const int num_obs = static_cast<int>(scan.observations.size());
  summary.observations = num_obs;
  std::vector<Association> associations;
  std::vector<bool> in_view(static_cast<size_t>(numLandmarks()), false);
  std::vector<AssociationCandidate> candidates;
  for (int j = 0; j < numLandmarks(); ++j) {
    RangeBearingJacobians H;
    Eigen::Matrix2d HPHt;
    const RangeBearing predicted = predictObservation(scan.T_base_sensor, j, &H, &HPHt);
    in_view[static_cast<size_t>(j)] = scan.covers(predicted);
    if (options_.association.use_known_ids) continue;
    for (int i = 0; i < num_obs; ++i) {
      const LandmarkObservation& o = scan.observations[static_cast<size_t>(i)];
      const Eigen::Vector2d nu = innovation(o.z, predicted);
      const Eigen::Matrix2d S = HPHt + o.covariance();
      candidates.push_back({i, j, nu.dot(S.inverse() * nu)});
    }
  }
  if (options_.association.use_known_ids) {
    std::vector<int64_t> observation_ids, landmark_ids;
    for (const auto& o : scan.observations) observation_ids.push_back(o.id);
    for (const auto& t : tracks_) landmark_ids.push_back(t.known_id);
    associations = associateByIds(observation_ids, landmark_ids);
  } else {
    associations = associate(num_obs, std::move(candidates), options_.association);
  }
  std::vector<bool> seen(static_cast<size_t>(numLandmarks()), false);
  for (int i = 0; i < num_obs; ++i) {
    const Association& a = associations[static_cast<size_t>(i)];
    const LandmarkObservation& o = scan.observations[static_cast<size_t>(i)];
    if (a.kind != AssociationKind::kLandmark) continue;
    correct(o, scan.T_base_sensor, a.landmark);
    tracks_[static_cast<size_t>(a.landmark)].seen(o.id, &summary);
    seen[static_cast<size_t>(a.landmark)] = true;
    ++summary.associated;
  }
  std::vector<bool> remove(static_cast<size_t>(numLandmarks()), false);
  for (int j = 0; j < numLandmarks(); ++j) {
    LandmarkTrack& track = tracks_[static_cast<size_t>(j)];
    if (!seen[static_cast<size_t>(j)] && in_view[static_cast<size_t>(j)]) track.missed();
    remove[static_cast<size_t>(j)] = track.prune(options_.pruning);
    summary.pruned += remove[static_cast<size_t>(j)] ? 1 : 0;
  }
  if (summary.pruned > 0) removeLandmarks(remove);
  for (int i = 0; i < num_obs; ++i) {
    const Association& a = associations[static_cast<size_t>(i)];
    const LandmarkObservation& o = scan.observations[static_cast<size_t>(i)];
    if (a.kind == AssociationKind::kAmbiguous) ++summary.ambiguous;
    if (a.kind != AssociationKind::kNew) continue;
    for (const auto& t : tracks_) summary.duplicates += (o.id >= 0 && t.known_id == o.id) ? 1 : 0;
    addLandmark(o, scan.T_base_sensor);
    ++summary.created;
  }
  return summary;
}

std::vector<LandmarkEstimate> EkfSlam::landmarks() const {
  std::vector<LandmarkEstimate> out;
  for (int j = 0; j < numLandmarks(); ++j) {
    const LandmarkTrack& t = tracks_[static_cast<size_t>(j)];
    out.push_back({t.id, t.known_id, landmarkMean(j), P_.block<2, 2>(at(j), at(j)), t.observations});
  }
  return out;
}

}  // namespace cairn::landmarks
