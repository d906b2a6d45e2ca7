#pragma once

// FastSLAM (Montemerlo et al. 2002/2003): a particle filter over the robot's path in which
// every particle carries its own map of landmarks, each a small 2x2 EKF. Associations are made
// per particle under the same Mahalanobis gate as EKF-SLAM. With proposal "observations"
// (FastSLAM 2.0) each particle's new pose is drawn from the motion model updated with the
// scan's associated observations and weighted by their marginal likelihood; with "motion"
// (FastSLAM 1.0) it is drawn from the motion model alone. Particles are resampled (low
// variance) when the effective sample size drops below resample_threshold * N.
//
// Odometry increments are gathered until the next scan, where the proposal needs them.

#include <random>
#include <vector>

#include <Eigen/Core>

#include "core/odometry_motion_model.h"
#include "landmarks/data_association.h"
#include "landmarks/landmark_slam.h"
#include "landmarks/landmark_track.h"

namespace cairn::landmarks {

class FastSlam : public LandmarkSlam {
 public:
  FastSlam(const LandmarkSlamOptions& options, const Pose2& T_map_base);

  void predict(const Pose2& odometry_increment, double dt_s) override;
  UpdateSummary update(const LandmarkScan& scan) override;
  Pose2 pose() const override;  // the weighted mean of the particles (moved by odometry not yet used)
  Eigen::Matrix3d poseCovariance() const override;
  std::vector<LandmarkEstimate> landmarks() const override;  // of the particle weighted highest at the last scan

  double effectiveSampleSize() const;
  int resamplings() const { return resamplings_; }

 private:
  struct Landmark {
    LandmarkTrack track;
    Eigen::Vector2d mean;
    Eigen::Matrix2d covariance;
  };
  struct Particle {
    Pose2 pose;
    double log_weight = 0.0;
    std::vector<Landmark> landmarks;
    int64_t next_id = 0;
  };
  UpdateSummary updateParticle(const LandmarkScan& scan, Particle* particle);
  std::vector<Association> associateParticle(const LandmarkScan& scan, const Particle& particle, const Pose2& pose,
                                             const Eigen::Matrix3d& pose_covariance) const;
  Pose2 drawPose(const LandmarkScan& scan, const Particle& particle, const std::vector<Association>& associations,
                 const Pose2& mean, const Eigen::Matrix3d& covariance);
  void normalizeAndResample();
  std::vector<double> weights() const;

  LandmarkSlamOptions options_;
  OdometryMotionModel motion_;
  std::vector<Particle> particles_;
  std::mt19937_64 rng_;
  Pose2 pending_increment_;
  double pending_dt_s_ = 0.0;
  size_t best_ = 0;
  int resamplings_ = 0;
};

}  // namespace cairn::landmarks
