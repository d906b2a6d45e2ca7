#include "localization/particle_set.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include <Eigen/Eigenvalues>

#include "core/angles.h"

namespace cairn::localization {
namespace {

int64_t binKey(const Pose2& p, const HistogramBins& bins) {
  const auto ix = static_cast<int64_t>(std::floor(p.x() / bins.xy_m));
  const auto iy = static_cast<int64_t>(std::floor(p.y() / bins.xy_m));
  const auto it = static_cast<int64_t>(std::floor((p.yaw() + kPi) / bins.yaw_rad));
  return ((ix & 0x1FFFFF) << 42) | ((iy & 0x1FFFFF) << 21) | (it & 0x1FFFFF);
}

int64_t xyKey(const Pose2& p, double size_m) {
  const auto ix = static_cast<int64_t>(std::floor(p.x() / size_m));
  const auto iy = static_cast<int64_t>(std::floor(p.y() / size_m));
  return ((ix & 0xFFFFFFF) << 32) | (iy & 0xFFFFFFF);
}

}  // namespace

int kldSampleCount(int k, double epsilon, double z) {
  if (k <= 1) return 1;
  const double a = 2.0 / (9.0 * (k - 1));
  const double b = 1.0 - a + std::sqrt(a) * z;
  return static_cast<int>(std::ceil((k - 1) / (2.0 * epsilon) * b * b * b));
}

int countOccupiedBins(const std::vector<Particle>& particles, const HistogramBins& bins) {
  std::unordered_set<int64_t> occupied;
  occupied.reserve(particles.size());
  for (const auto& p : particles) occupied.insert(binKey(p.pose, bins));
  return static_cast<int>(occupied.size());
}

std::vector<int> lowVarianceResample(const std::vector<Particle>& particles, int n, std::mt19937_64& rng) {
  std::vector<int> indices;
  if (particles.empty() || n <= 0) return indices;
  indices.reserve(static_cast<size_t>(n));
  const double step = 1.0 / n;
  double u = std::uniform_real_distribution<double>(0.0, step)(rng);
  double cumulative = particles[0].weight;
  size_t i = 0;
  for (int m = 0; m < n; ++m) {
    while (u > cumulative && i + 1 < particles.size()) cumulative += particles[++i].weight;
    indices.push_back(static_cast<int>(i));
    u += step;
  }
  return indices;
}

ParticleEstimate estimateParticles(const std::vector<Particle>& particles, const HistogramBins& bins,
                                   double radius_m) {
  ParticleEstimate estimate;
  if (particles.empty()) return estimate;
  // The heaviest xy bin, then the weighted mean of everything within radius_m of its mean.
  std::unordered_map<int64_t, std::pair<double, Eigen::Vector2d>> weight_of;
  for (const auto& p : particles) {
    auto [it, inserted] = weight_of.try_emplace(xyKey(p.pose, bins.xy_m), 0.0, Eigen::Vector2d::Zero());
    (void)inserted;
    auto& bin = it->second;
    bin.first += p.weight;
    bin.second += p.weight * p.pose.translation();
  }
  auto best = weight_of.begin();
  for (auto it = weight_of.begin(); it != weight_of.end(); ++it) {
    if (it->second.first > best->second.first) best = it;
  }
  const Eigen::Vector2d seed = best->second.second / std::max(best->second.first, 1e-300);
  double w = 0.0, c = 0.0, s = 0.0;
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();
  for (const auto& p : particles) {
    if ((p.pose.translation() - seed).norm() > radius_m) continue;
    w += p.weight;
    xy += p.weight * p.pose.translation();
    c += p.weight * std::cos(p.pose.yaw());
    s += p.weight * std::sin(p.pose.yaw());
  }
  if (w <= 0.0) {
    estimate.mean = Pose2(seed, 0.0);
    return estimate;
  }
  estimate.mean = Pose2(xy / w, std::atan2(s, c));
  estimate.cluster_weight = w;
  double total = 0.0;
  for (const auto& p : particles) {
    const Eigen::Vector3d d(p.pose.x() - estimate.mean.x(), p.pose.y() - estimate.mean.y(),
                            angleDiff(p.pose.yaw(), estimate.mean.yaw()));
    estimate.covariance += p.weight * d * d.transpose();
    total += p.weight;
  }
  if (total > 0.0) estimate.covariance /= total;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(estimate.covariance.topLeftCorner<2, 2>());
  estimate.spread_std_m = std::sqrt(std::max(0.0, solver.eigenvalues().maxCoeff()));
  return estimate;
}

}  // namespace cairn::localization
