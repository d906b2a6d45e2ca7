#include "localization/amcl.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

#include "core/angles.h"
#include "core/options_check.h"

namespace cairn::localization {
namespace {

// The reversed step must find the robot about as well as the last update did.
constexpr double kGoodMatchFraction = 0.7;

}  // namespace

Amcl::Amcl(const AmclOptions& options, LocalizationMap map, UpdateGate gate)
    : options_(options::checked(options, "AMCL options")),
      map_(std::move(map)),
      sensor_(makeSensorModel(options.sensor, map_)),
      motion_(options.motion),
      gate_(gate),
      bins_{options.bin_xy_m, degToRad(options.bin_yaw_deg)},
      rng_(static_cast<uint64_t>(options.seed)) {
  for (int i = 0; i < map_.width * map_.height; ++i) {
    if (map_.cells[static_cast<size_t>(i)] == 0) free_cells_.push_back(i);
  }
}

Pose2 Amcl::randomFreePose() {
  std::uniform_int_distribution<size_t> pick(0, free_cells_.size() - 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int cell = free_cells_[pick(rng_)];
  const double x = map_.origin_x_m + (cell % map_.width + unit(rng_)) * map_.resolution_m;
  const double y = map_.origin_y_m + (cell / map_.width + unit(rng_)) * map_.resolution_m;
  return Pose2(x, y, -kPi + 2.0 * kPi * unit(rng_));
}

bool Amcl::setInitialPose(const Pose2& T_map_base, const Eigen::Matrix3d& covariance) {
  std::string problem;
  if (!checkInitialPose(T_map_base, covariance, map_.isFreeAt(T_map_base.x(), T_map_base.y()), &problem)) {
    ++status_.num_rejected_initial_poses;
    status_.last_problem = problem;
    return false;
  }
  Eigen::LLT<Eigen::Matrix3d> llt(covariance);
  Eigen::Matrix3d L = llt.info() == Eigen::Success ? Eigen::Matrix3d(llt.matrixL())
                                                   : Eigen::Matrix3d(covariance.diagonal().cwiseSqrt().asDiagonal());
  std::normal_distribution<double> normal(0.0, 1.0);
  particles_.assign(static_cast<size_t>(options_.max_particles), Particle{});
  for (auto& p : particles_) {
    const Eigen::Vector3d d = L * Eigen::Vector3d(normal(rng_), normal(rng_), normal(rng_));
    p.pose = Pose2(T_map_base.x() + d.x(), T_map_base.y() + d.y(), T_map_base.yaw() + d.z());
    p.weight = 1.0 / options_.max_particles;
  }
  have_odom_ = false;
  w_slow_ = w_fast_ = 0.0;
  status_.state = LocalizerState::kTracking;
  status_.lost = false;
  updateEstimate(latest_utime_, T_odom_latest_);
  estimate_.T_map_base = T_map_base;
  estimate_.T_map_odom = T_map_base * T_odom_latest_.inverse();
  return true;
}

void Amcl::startGlobalLocalization() {
  particles_.assign(static_cast<size_t>(options_.global_particles), Particle{});
  for (auto& p : particles_) {
    p.pose = randomFreePose();
    p.weight = 1.0 / options_.global_particles;
  }
  have_odom_ = false;
  w_slow_ = w_fast_ = 0.0;
  status_.state = LocalizerState::kGlobal;
  status_.lost = true;
  updateEstimate(latest_utime_, T_odom_latest_);
}

double Amcl::weigh(const ScanBeams& scan) {
  const size_t n = particles_.size();
  log_weights_.resize(n);
  double best = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n; ++i) {
    log_weights_[i] = sensor_->logLikelihood(particles_[i].pose, scan);
    best = std::max(best, log_weights_[i]);
  }
  const double terms = std::max(1, sensor_->numTerms(scan));
  double total = 0.0;
  double per_beam = 0.0;
  for (size_t i = 0; i < n; ++i) {
    particles_[i].weight = std::exp(log_weights_[i] - best);
    total += particles_[i].weight;
    per_beam += std::exp(log_weights_[i] / terms);
  }
  for (auto& p : particles_) p.weight /= total;
  best_per_beam_ = n ? std::exp(best / terms) : 0.0;
  return n ? per_beam / static_cast<double>(n) : 0.0;
}

void Amcl::resample() {
  updates_since_resample_ = 0;
  const double p_random = w_slow_ > 0.0 ? std::max(0.0, 1.0 - w_fast_ / w_slow_) : 0.0;
  // KLD: the bins a full-size draw from the weighted set would occupy set the count.
  std::vector<Particle> drawn;
  drawn.reserve(static_cast<size_t>(options_.max_particles));
  for (int i : lowVarianceResample(particles_, options_.max_particles, rng_)) drawn.push_back(particles_[i]);
  const int k = countOccupiedBins(drawn, bins_);
  const int n = std::clamp(kldSampleCount(k, options_.kld_epsilon, options_.kld_z), options_.min_particles,
                           options_.max_particles);
  const int n_random = p_random > 0.0 ? std::binomial_distribution<int>(n, std::min(1.0, p_random))(rng_) : 0;
  std::vector<Particle> next;
  next.reserve(static_cast<size_t>(n));
  for (int i : lowVarianceResample(particles_, n - n_random, rng_)) next.push_back(particles_[i]);
  for (int i = 0; i < n_random; ++i) next.push_back(Particle{randomFreePose(), 0.0});
  status_.num_random_particles += n_random;
  for (auto& p : next) p.weight = 1.0 / n;
  particles_.swap(next);
}

bool Amcl::addScan(Utime utime, const Pose2& T_odom_base, const ScanBeams& scan) {
  T_odom_latest_ = T_odom_base;
  latest_utime_ = utime;
  if (!admitScan(scan, &status_, &estimate_)) return false;
  if (have_odom_ && !gate_.due(T_odom_last_update_, T_odom_base)) return false;
  if (have_odom_) {
    const Pose2 increment = checkReversedOdometry(T_odom_last_update_.between(T_odom_base), scan);
    const double dt_s = utimeToSeconds(utime - last_update_utime_);
    for (auto& p : particles_) p.pose = motion_.sample(p.pose, increment, dt_s, rng_);
  }
  T_odom_last_update_ = T_odom_base;
  last_update_utime_ = utime;
  have_odom_ = true;
  const double w_avg = weigh(scan);
  w_slow_ = w_slow_ == 0.0 ? w_avg : w_slow_ + options_.recovery_alpha_slow * (w_avg - w_slow_);
  w_fast_ = w_fast_ == 0.0 ? w_avg : w_fast_ + options_.recovery_alpha_fast * (w_avg - w_fast_);
  status_.score = best_per_beam_;
  ++status_.num_updates;
  // The estimate comes from the weighted set, before resampling adds its noise.
  updateEstimate(utime, T_odom_base);
  updateState(best_per_beam_);
  if (++updates_since_resample_ >= options_.resample_interval) resample();
  estimate_.stale = false;
  return true;
}

Pose2 Amcl::checkReversedOdometry(const Pose2& increment, const ScanBeams& scan) {
  const ReversedOdometryCheck& check = options_.reversed_odometry;
  if (!check.enabled || status_.state != LocalizerState::kTracking || particles_.empty()) return increment;
  // Reversing moves the robot by twice the step: worth checking only beyond the noise.
  if (2.0 * std::hypot(increment.x(), increment.y()) <= motion_.clearlyOffM(increment, map_.resolution_m)) {
    return increment;
  }
  const Pose2 reversed = OdometryMotionModel::reversed(increment);
  const double terms = std::max(1, sensor_->numTerms(scan));
  const size_t n = particles_.size();
  const size_t k = std::min(n, static_cast<size_t>(check.particles_scored));
  double best_measured = 0.0, best_reversed = 0.0;
  for (size_t j = 0; j < k; ++j) {
    const Pose2& pose = particles_[j * n / k].pose;
    best_measured = std::max(best_measured, std::exp(sensor_->logLikelihood(pose * increment, scan) / terms));
    best_reversed = std::max(best_reversed, std::exp(sensor_->logLikelihood(pose * reversed, scan) / terms));
  }
  if (best_reversed > best_measured + check.min_score_gain && best_reversed >= kGoodMatchFraction * best_per_beam_) {
    ++num_reversed_odometry_;
    return reversed;
  }
  return increment;
}

void Amcl::updateEstimate(Utime utime, const Pose2& T_odom_base) {
  const ParticleEstimate e = estimateParticles(particles_, bins_, options_.cluster_radius_m);
  estimate_.valid = status_.state != LocalizerState::kUninitialized;
  estimate_.utime = utime;
  estimate_.T_map_base = e.mean;
  estimate_.covariance = e.covariance;
  estimate_.T_map_odom = e.mean * T_odom_base.inverse();
  status_.num_particles = static_cast<int>(particles_.size());
  spread_std_m_ = e.spread_std_m;
}

void Amcl::updateState(double best_per_beam) {
  const bool poor = best_per_beam < options_.lost_min_score;
  if (status_.state == LocalizerState::kTracking && (spread_std_m_ > options_.lost_std_m || poor)) {
    status_.state = LocalizerState::kLost;
    status_.last_problem = poor ? "scan likelihood dropped: recovering" : "particles spread out: recovering";
  } else if (status_.state != LocalizerState::kTracking && spread_std_m_ < options_.tracking_std_m && !poor) {
    if (status_.state == LocalizerState::kLost) ++status_.num_recoveries;
    status_.state = LocalizerState::kTracking;
  }
  status_.lost = status_.state != LocalizerState::kTracking;
}

LocalizationEstimate Amcl::estimate() const {
  LocalizationEstimate e = estimate_;
  e.utime = latest_utime_;
  e.T_map_base = e.T_map_odom * T_odom_latest_;
  return e;
}

}  // namespace cairn::localization
