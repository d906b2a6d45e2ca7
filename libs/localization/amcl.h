#pragma once

#include <memory>
#include <random>
#include <vector>

#include "core/odometry_motion_model.h"
#include "localization/localization_map.h"
#include "localization/localizer.h"
#include "localization/particle_set.h"
#include "localization/sensor_model.h"

namespace cairn::localization {

// AMCL's odometry noise in the shared model's four terms (core/odometry_motion_model.h).
// nav2's defaults (alpha1..4 = 0.2 in Thrun's rotate-translate-rotate form) spread about
// as much as (0.45, 0.3, 0.6, 0.45) here at AMCL's 0.2 m / 0.2 rad update gate (0.09 m and
// 0.13 rad for 0.2 m straight on); two thirds of that tracked the benchmark logs better
// (bench/localization/README.md). More than GMapping's defaults: AMCL's particles are not
// matched to the scan.
inline OdometryMotionModelOptions amclMotionDefaults() {
  OdometryMotionModelOptions o;
  o.translation_per_translation = 0.3;
  o.translation_per_rotation = 0.2;
  o.rotation_per_translation = 0.4;
  o.rotation_per_rotation = 0.3;
  return o;
}

// Odometry that reports backing up as forward motion (Freiburg 079): before the motion
// update, the scan is scored for the best particles moved by the measured step and by the
// step with its translation reversed, without noise (particles_scored of them, evenly
// spread through the set); the reversed step moves every particle when its best per-beam
// likelihood beats the measured step's by min_score_gain
// and is at least 0.7 of the last update's (the robot must be found, not two bad guesses).
// Only while tracking, and only for steps whose reversal moves the robot clearly beyond
// the motion noise (OdometryMotionModel::clearlyOffM, a map cell at least).
struct ReversedOdometryCheck {
  bool enabled = true;
  double min_score_gain = 0.02;
  int particles_scored = 100;
  template <class V> void visit(V& v) {
    v("enabled", enabled);
    v("min_score_gain", min_score_gain, options::Range(0.0, 1.0));
    v("particles_scored", particles_scored, options::Range(1, 100000));
  }
};

// nav2_amcl's defaults where it has them.
struct AmclOptions {
  int min_particles = 500;
  int max_particles = 5000;
  int global_particles = 50000;  // a uniform start needs a particle near the truth; KLD then shrinks the set
  double kld_epsilon = 0.05;     // nav2 pf_err
  double kld_z = 2.326;          // nav2 pf_z 0.99
  double bin_xy_m = 0.5;
  double bin_yaw_deg = 10.0;
  double recovery_alpha_slow = 0.001;
  double recovery_alpha_fast = 0.1;
  int resample_interval = 1;
  double cluster_radius_m = 1.0;
  double lost_std_m = 1.0;          // particle spread (std) above which the robot is lost
  double tracking_std_m = 0.3;      // a global search counts as converged below this spread
  double lost_min_score = 0.3;      // lost when the best particle's per-beam likelihood falls below this
  int seed = 1;
  OdometryMotionModelOptions motion = amclMotionDefaults();
  ReversedOdometryCheck reversed_odometry;
  SensorModelOptions sensor;
  template <class V> void visit(V& v) {
    v("min_particles", min_particles, options::Range(1, 10000000));
    v("max_particles", max_particles, options::Range(1, 10000000));
    v("global_particles", global_particles, options::Range(1, 10000000));
    v("kld_epsilon", kld_epsilon, options::Range(1e-6, 1.0));
    v("kld_z", kld_z, options::Range(0.0, 10.0));
    v("bin_xy_m", bin_xy_m, options::Range(0.001, 100.0));
    v("bin_yaw_deg", bin_yaw_deg, options::Range(0.01, 360.0));
    v("recovery_alpha_slow", recovery_alpha_slow, options::Range(0.0, 1.0));
    v("recovery_alpha_fast", recovery_alpha_fast, options::Range(0.0, 1.0));
    v("resample_interval", resample_interval, options::Range(1, 1000));
    v("cluster_radius_m", cluster_radius_m, options::Range(0.01, 100.0));
    v("lost_std_m", lost_std_m, options::Range(0.0, 1000.0));
    v("tracking_std_m", tracking_std_m, options::Range(0.0, 1000.0));
    v("lost_min_score", lost_min_score, options::Range(0.0, 1.0));
    v("seed", seed, options::AtLeast(0));
    v("motion", motion);
    v("reversed_odometry", reversed_odometry);
    v("sensor", sensor);
  }
  bool isValid(std::string* error) const {
    if (min_particles <= max_particles) return true;
    *error = "min_particles must not exceed max_particles";
    return false;
  }
};

// Adaptive Monte Carlo localization (Thrun, Burgard, Fox: Probabilistic Robotics,
// ch. 8): odometry motion model, likelihood-field or beam sensor model, KLD-adaptive
// particle count, low-variance resampling and augmented-MCL recovery (random particles
// while the short-term likelihood average falls below the long-term one).
class Amcl : public Localizer {
 public:
  Amcl(const AmclOptions& options, LocalizationMap map, UpdateGate gate);
  // The sensor model refers to map_: no copies or moves.
  Amcl(const Amcl&) = delete;
  Amcl& operator=(const Amcl&) = delete;

  bool setInitialPose(const Pose2& T_map_base, const Eigen::Matrix3d& covariance) override;
  void startGlobalLocalization() override;
  bool addScan(Utime utime, const Pose2& T_odom_base, const ScanBeams& scan) override;
  LocalizationEstimate estimate() const override;
  LocalizerStatus status() const override { return status_; }
  const char* algorithm() const override { return "amcl"; }
  // Updates whose odometry step was taken reversed (options.reversed_odometry).
  int numReversedOdometry() const { return num_reversed_odometry_; }

  const std::vector<Particle>& particles() const { return particles_; }
  const LocalizationMap& map() const { return map_; }
  const SensorModel& sensorModel() const { return *sensor_; }
  // The weighting step alone (for benchmarks): sets every particle's weight from the scan
  // and returns the mean per-beam likelihood.
  double weigh(const ScanBeams& scan);

 private:
  Pose2 randomFreePose();
  void resample();
  void updateEstimate(Utime utime, const Pose2& T_odom_base);
  void updateState(double best_per_beam);
  // The odometry step since the last update, reversed when the scan says the odometry
  // reported a back-up as forward motion (options_.reversed_odometry).
  Pose2 checkReversedOdometry(const Pose2& increment, const ScanBeams& scan);

  AmclOptions options_;
  LocalizationMap map_;  // before the sensor model, which refers to it
  std::unique_ptr<SensorModel> sensor_;
  OdometryMotionModel motion_;
  UpdateGate gate_;
  HistogramBins bins_;
  std::mt19937_64 rng_;
  std::vector<int> free_cells_;
  std::vector<Particle> particles_;
  std::vector<double> log_weights_;
  bool have_odom_ = false;
  Pose2 T_odom_last_update_;
  Utime last_update_utime_ = 0;
  Pose2 T_odom_latest_;
  Utime latest_utime_ = 0;
  double w_slow_ = 0.0;
  double w_fast_ = 0.0;
  int updates_since_resample_ = 0;
  double spread_std_m_ = 0.0;
  double best_per_beam_ = 0.0;
  int num_reversed_odometry_ = 0;
  LocalizationEstimate estimate_;
  LocalizerStatus status_;
};

}  // namespace cairn::localization
