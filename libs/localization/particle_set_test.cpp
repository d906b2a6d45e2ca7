#include <random>

#include "core/angles.h"
#include "localization/particle_set.h"
#include "testing/catch.h"

namespace cairn::localization {
namespace {

TEST_CASE("the KLD bound grows with the bins the posterior spans") {
  CHECK(kldSampleCount(1, 0.05, 2.326) == 1);
  // Fox 2003, eq. 15 by hand for k = 2: (1 / 0.1) * (1 - 2/9 + sqrt(2/9) * 2.326)^3.
  const double a = 2.0 / 9.0;
  const double expected = 10.0 * std::pow(1.0 - a + std::sqrt(a) * 2.326, 3);
  CHECK(kldSampleCount(2, 0.05, 2.326) == static_cast<int>(std::ceil(expected)));
  int previous = 0;
  for (int k : {2, 10, 100, 1000}) {
    const int n = kldSampleCount(k, 0.05, 2.326);
    CHECK(n > previous);
    previous = n;
  }
  CHECK(kldSampleCount(100, 0.01, 2.326) > kldSampleCount(100, 0.05, 2.326));
}

TEST_CASE("low-variance resampling keeps each particle about n times its weight") {
  std::vector<Particle> particles(4);
  const double weights[4] = {0.5, 0.25, 0.125, 0.125};
  for (int i = 0; i < 4; ++i) particles[i] = {Pose2(i, 0, 0), weights[i]};
  std::mt19937_64 rng(4);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<int> count(4, 0);
    for (int i : lowVarianceResample(particles, 80, rng)) ++count[i];
    // Systematic resampling: each count is within one of n * weight.
    for (int i = 0; i < 4; ++i) CHECK(std::abs(count[i] - 80 * weights[i]) <= 1.0);
  }
}

TEST_CASE("the estimate is the heaviest cluster, and the covariance shows a second one") {
  std::vector<Particle> particles;
  for (int i = 0; i < 70; ++i) particles.push_back({Pose2(1.0 + 0.001 * i, 2.0, 0.1), 0.7 / 70});
  for (int i = 0; i < 30; ++i) particles.push_back({Pose2(8.0, -3.0, 3.0), 0.3 / 30});
  const ParticleEstimate e = estimateParticles(particles, HistogramBins{}, 1.0);
  CHECK(e.mean.x() == Approx(1.0345).margin(1e-3));
  CHECK(e.mean.y() == Approx(2.0));
  CHECK(e.mean.yaw() == Approx(0.1));
  CHECK(e.cluster_weight == Approx(0.7));
  CHECK(e.spread_std_m > 2.0);
  CHECK(countOccupiedBins(particles, HistogramBins{}) == 2);
}

}  // namespace
}  // namespace cairn::localization
