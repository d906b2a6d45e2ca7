#pragma once

#include <memory>
#include <random>
#include <vector>

#include "localization/localization_map.h"
#include "localization/localizer.h"
#include "localization/motion_model.h"
#include "localization/particle_set.h"
#include "localization/sensor_model.h"

namespace cairn::localization {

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
  MotionModelOptions motion;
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

  AmclOptions options_;
  LocalizationMap map_;  // before the sensor model, which refers to it
  std::unique_ptr<SensorModel> sensor_;
  MotionModel motion_;
  UpdateGate gate_;
  HistogramBins bins_;
  std::mt19937_64 rng_;
  std::vector<int> free_cells_;
  std::vector<Particle> particles_;
  std::vector<double> log_weights_;
  bool have_odom_ = false;
  Pose2 T_odom_last_update_;
  Pose2 T_odom_latest_;
  Utime latest_utime_ = 0;
  double w_slow_ = 0.0;
  double w_fast_ = 0.0;
  int updates_since_resample_ = 0;
  double spread_std_m_ = 0.0;
  double best_per_beam_ = 0.0;
  LocalizationEstimate estimate_;
  LocalizerStatus status_;
};

}  // namespace cairn::localization
