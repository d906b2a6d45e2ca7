#include "particle_slam/particle_filter.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

#include "core/angles.h"
#include "core/options_check.h"
#include "particle_slam/resampling.h"

namespace cairn::particle_slam {

TrajectoryNode::~TrajectoryNode() {
  std::shared_ptr<TrajectoryNode> next = std::move(parent);
  while (next && next.use_count() == 1) next = std::move(next->parent);
}

ParticleFilter::ParticleFilter(const ParticleFilterOptions& options)
    : options_(options::checked(options, "particle filter options")),
      motion_(options.motion_model),
      matcher_(options.scan_matcher),
      rng_(static_cast<uint64_t>(options.seed)) {}

void ParticleFilter::initialize(const Pose2& pose, const mapping::RangeData& scan_base) {
  CowGrid map(options_.resolution_m);
  map.insertScan(mapping::transformRangeData(scan_base, pose), options_.max_usable_range_m);
  auto root = std::make_shared<TrajectoryNode>(0, pose, nullptr);
  particles_.assign(static_cast<size_t>(options_.num_particles), Particle{pose, pose, 0.0, 0.0, map, root});
  num_steps_ = 1;
}

bool ParticleFilter::drawParticle(Particle* particle, const Pose2& odometry_increment, double dt_s,
                                  const MatchScan& scan, const std::optional<Pose2>& tracked_increment,
                                  double* score_out) {
  const Pose2 from = particle->pose;
  // As GMapping, the match starts from the particle's motion-model prediction: particles
  // that share a parent and a map still start apart, which keeps the filter diverse.
  const Pose2 drawn = predicted_since_step_ ? particle->predicted : motion_.sample(from, odometry_increment, dt_s, rng_);
  Pose2 match;
  double score = matcher_.optimize(particle->map, drawn, scan, &match);
  if (tracked_increment && options_.proposal.tracked_start) {
    // The same motion-noise draw about the tracked increment instead of the odometry's.
    const Pose2 noise = (from * motion_.meanIncrement(odometry_increment, dt_s)).between(drawn);
    Pose2 tracked_match;
    const double tracked_score = matcher_.optimize(particle->map, from * *tracked_increment * noise, scan, &tracked_match);
    if (tracked_score > score) {
      score = tracked_score;
      match = tracked_match;
      ++num_tracked_in_step_;
    }
  }
  *score_out = score;
  if (!(score > options_.minimum_score)) {
    particle->pose = drawn;
    const double l = matcher_.scoreAndLikelihood(particle->map, particle->pose, scan).log_likelihood;
    particle->log_weight += l;
    particle->total_log_weight += l;
    return false;
  }
  const ProposalOptions& p = options_.proposal;
  if (p.refine_lines.iterations > 0) {
    const Pose2 coarse = match;
    if (matcher_.refineToLines(particle->map, coarse, scan, p.refine_lines, &match)) ++num_line_refined_;
  }
  // The likelihood times the motion prior on a small grid around the match.
  const int nl = static_cast<int>(std::floor(p.linear_range_m / p.linear_step_m + 1e-9));
  const int na = static_cast<int>(std::floor(p.angular_range_rad / p.angular_step_rad + 1e-9));
  std::vector<Eigen::Vector3d> offsets;
  std::vector<double> log_q;
  for (int ix = -nl; ix <= nl; ++ix) {
    for (int iy = -nl; iy <= nl; ++iy) {
      for (int ia = -na; ia <= na; ++ia) {
        const Eigen::Vector3d offset(ix * p.linear_step_m, iy * p.linear_step_m, ia * p.angular_step_rad);
        const Pose2 x(match.x() + offset.x(), match.y() + offset.y(), match.yaw() + offset.z());
        const double l = matcher_.scoreAndLikelihood(particle->map, x, scan).log_likelihood;
        offsets.push_back(offset);
        log_q.push_back(l + motion_.logDensity(from, odometry_increment, dt_s, x));
      }
    }
  }
  const double max_q = *std::max_element(log_q.begin(), log_q.end());
  double sum = 0.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (size_t j = 0; j < offsets.size(); ++j) {
    const double w = std::exp(log_q[j] - max_q);
    sum += w;
    mean += w * offsets[j];
  }
  mean /= sum;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (size_t j = 0; j < offsets.size(); ++j) {
    const Eigen::Vector3d d = offsets[j] - mean;
    covariance += std::exp(log_q[j] - max_q) / sum * d * d.transpose();
  }
  // A floor keeps the factorisation defined when one sample holds all the mass.
  covariance.diagonal() += Eigen::Vector3d(1e-8, 1e-8, 1e-8);
  const Eigen::Matrix3d L = covariance.llt().matrixL();
  std::normal_distribution<double> normal(0.0, 1.0);
  const Eigen::Vector3d n(normal(rng_), normal(rng_), normal(rng_));
  const Eigen::Vector3d draw = mean + L * n;
  particle->pose = Pose2(match.x() + draw.x(), match.y() + draw.y(), match.yaw() + draw.z());
  // eta = integral of likelihood x prior, as a sum over the grid cells' volume.
  const double cell_volume = p.linear_step_m * p.linear_step_m * p.angular_step_rad;
  const double log_eta = max_q + std::log(sum) + std::log(cell_volume);
  particle->log_weight += log_eta;
  particle->total_log_weight += log_eta;
  return true;
}

std::vector<double> ParticleFilter::normalizedWeights() const {
  std::vector<double> w;
  if (particles_.empty()) return w;
  double max_l = -std::numeric_limits<double>::infinity();
  for (const Particle& particle : particles_) max_l = std::max(max_l, particle.log_weight);
  const double gain = 1.0 / (options_.likelihood_gain * static_cast<double>(particles_.size()));
  double sum = 0.0;
  for (const Particle& particle : particles_) {
    w.push_back(std::exp(gain * (particle.log_weight - max_l)));
    sum += w.back();
  }
  for (double& x : w) x /= sum;
  return w;
}

int ParticleFilter::bestIndex() const {
  int best = 0;
  for (size_t i = 1; i < particles_.size(); ++i) {
    if (particles_[i].total_log_weight > particles_[static_cast<size_t>(best)].total_log_weight) best = static_cast<int>(i);
  }
  return best;
}

void ParticleFilter::predict(const Pose2& odometry_increment, double dt_s) {
  for (Particle& particle : particles_) particle.predicted = motion_.sample(particle.predicted, odometry_increment, dt_s, rng_);
  predicted_since_step_ = true;
}

StepStats ParticleFilter::update(const Pose2& odometry_increment, double dt_s, const mapping::RangeData& scan_base,
                                 const std::optional<Pose2>& tracked_increment) {
  StepStats stats;
  num_tracked_in_step_ = 0;
  const MatchScan scan = makeMatchScan(scan_base, options_.max_usable_range_m, options_.scan_matcher.beam_skip,
                                       options_.resolution_m);
  stats.best_score = -1.0;
  for (Particle& particle : particles_) {
    double score = 0.0;
    if (drawParticle(&particle, odometry_increment, dt_s, scan, tracked_increment, &score)) {
      ++stats.num_matched;
    } else {
      ++stats.num_fallbacks;
    }
    stats.best_score = std::max(stats.best_score, score);
  }
  stats.num_tracked = num_tracked_in_step_;
  const std::vector<double> weights = normalizedWeights();
  stats.effective_sample_size = effectiveSampleSize(weights);
  // The scan goes in before resampling: copies of one parent then share its new tiles
  // instead of each writing the same cells.
  for (Particle& particle : particles_) {
    particle.map.insertScan(mapping::transformRangeData(scan_base, particle.pose), options_.max_usable_range_m);
    particle.node = std::make_shared<TrajectoryNode>(num_steps_, particle.pose, std::move(particle.node));
    particle.predicted = particle.pose;
  }
  predicted_since_step_ = false;
  if (stats.effective_sample_size < options_.resample_threshold * static_cast<double>(particles_.size())) {
    const std::vector<int> parents = lowVarianceResample(weights, rng_);
    std::vector<Particle> resampled;
    resampled.reserve(particles_.size());
    for (int parent : parents) {
      resampled.push_back(particles_[static_cast<size_t>(parent)]);
      resampled.back().log_weight = 0.0;
    }
    particles_ = std::move(resampled);
    ++num_resamples_;
    stats.resampled = true;
  }
  ++num_steps_;
  return stats;
}

}  // namespace cairn::particle_slam
