#pragma once

// EKF-SLAM with an augmented state: the robot pose (x, y, theta) followed by every landmark
// (x_l, y_l), with one full covariance. Odometry increments move the pose (noise from the
// shared odometry motion model); each scan's range-bearing observations are associated by
// Mahalanobis gate (data_association.h), applied one by one, and start new landmarks with
// their covariance and cross-covariance from the inverse observation. Unconfirmed landmarks
// that stop being seen are removed from the state.

#include <vector>

#include <Eigen/Core>

#include "core/odometry_motion_model.h"
#include "landmarks/landmark_slam.h"
#include "landmarks/landmark_track.h"

namespace cairn::landmarks {

class EkfSlam : public LandmarkSlam {
 public:
  EkfSlam(const LandmarkSlamOptions& options, const Pose2& T_map_base);

  void predict(const Pose2& odometry_increment, double dt_s) override;
  UpdateSummary update(const LandmarkScan& scan) override;
  Pose2 pose() const override;
  Eigen::Matrix3d poseCovariance() const override { return P_.topLeftCorner<3, 3>(); }
  std::vector<LandmarkEstimate> landmarks() const override;

  const Eigen::VectorXd& state() const { return x_; }
  const Eigen::MatrixXd& covariance() const { return P_; }

 private:
  int numLandmarks() const { return static_cast<int>(tracks_.size()); }
  static int at(int landmark) { return 3 + 2 * landmark; }
  Eigen::Vector2d landmarkMean(int j) const { return x_.segment<2>(at(j)); }
  // The predicted observation of landmark j and its covariance H P H^T (without the sensor noise).
  RangeBearing predictObservation(const Pose2& T_base_sensor, int j, RangeBearingJacobians* H,
                                  Eigen::Matrix2d* HPHt) const;
  void correct(const LandmarkObservation& o, const Pose2& T_base_sensor, int j);
  void addLandmark(const LandmarkObservation& o, const Pose2& T_base_sensor);
  void removeLandmarks(const std::vector<bool>& remove);

  LandmarkSlamOptions options_;
  OdometryMotionModel motion_;
  Eigen::VectorXd x_;
  Eigen::MatrixXd P_;
  std::vector<LandmarkTrack> tracks_;
  int64_t next_id_ = 0;
};

}  // namespace cairn::landmarks
