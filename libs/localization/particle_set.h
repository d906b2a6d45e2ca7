#pragma once

#include <random>
#include <vector>

#include <Eigen/Core>

#include "core/pose2.h"

namespace cairn::localization {

struct Particle {
  Pose2 pose;
  double weight = 0.0;  // normalised: the set sums to 1
};

// Fox 2003: the number of samples such that, with probability 1 - delta (z is its upper
// standard normal quantile), the KL divergence between the sample-based and the true
// posterior stays below epsilon, when the posterior spans k histogram bins.
int kldSampleCount(int k, double epsilon, double z);

struct HistogramBins {
  double xy_m = 0.5;
  double yaw_rad = 0.17;
};
// How many bins of (x, y, yaw) hold at least one of the particles.
int countOccupiedBins(const std::vector<Particle>& particles, const HistogramBins& bins);

// Low-variance (systematic) resampling: n draws from one random offset, each particle
// kept about n * weight times. Returns indices into `particles`.
std::vector<int> lowVarianceResample(const std::vector<Particle>& particles, int n, std::mt19937_64& rng);

struct ParticleEstimate {
  Pose2 mean;  // of the heaviest cluster
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // of all particles about that mean
  double spread_std_m = 0.0;  // sqrt of the largest xy eigenvalue of the covariance
  double cluster_weight = 0.0;
};

// The pose of the heaviest histogram bin's neighbourhood (particles within radius_m of
// that bin's mean), with a circular mean for yaw; the covariance spans every particle,
// so a multi-modal set reports its ambiguity.
ParticleEstimate estimateParticles(const std::vector<Particle>& particles, const HistogramBins& bins,
                                   double radius_m);

}  // namespace cairn::localization
