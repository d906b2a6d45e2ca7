#pragma once

// Landmark SLAM behind one interface: EKF-SLAM (ekf_slam.h) and the FastSLAM particle filter
// (fastslam.h), chosen by LandmarkSlamOptions::algorithm through makeLandmarkSlam().

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/pose2.h"
#include "landmarks/landmark_observation.h"
#include "landmarks/landmark_slam_options.h"

namespace cairn::landmarks {

struct LandmarkEstimate {
  int64_t id = 0;             // the filter's own numbering, in order of creation
  int64_t known_id = -1;      // the id of the observation that created it, if it had one
  Eigen::Vector2d p_map = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  int observations = 0;
};

// What one scan did. Observations that carry ids are checked against the landmark they went
// to: `agree` when it was created by an observation with the same id.
struct UpdateSummary {
  int observations = 0;
  int associated = 0;
  int created = 0;
  int ambiguous = 0;
  int pruned = 0;
  int agree = 0;
  int disagree = 0;
  int duplicates = 0;  // created although a landmark with the observation's id exists
  void add(const UpdateSummary& other);
};

class LandmarkSlam {
 public:
  virtual ~LandmarkSlam() = default;
  // Moves the robot by an odometry increment (in the frame of the previous pose) over dt_s.
  virtual void predict(const Pose2& odometry_increment, double dt_s) = 0;
  virtual UpdateSummary update(const LandmarkScan& scan) = 0;
  virtual Pose2 pose() const = 0;
  virtual Eigen::Matrix3d poseCovariance() const = 0;
  virtual std::vector<LandmarkEstimate> landmarks() const = 0;
};

// Throws std::invalid_argument when the options are not valid.
std::unique_ptr<LandmarkSlam> makeLandmarkSlam(const LandmarkSlamOptions& options, const Pose2& T_map_base);

}  // namespace cairn::landmarks
