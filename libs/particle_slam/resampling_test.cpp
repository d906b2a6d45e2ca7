#include "particle_slam/resampling.h"

#include <cmath>

#include "testing/catch.h"

namespace cairn::particle_slam {

TEST_CASE("low-variance resampling keeps N, draws each particle floor or ceil of N w times, and is unbiased") {
  const std::vector<double> w{0.05, 0.4, 0.01, 0.24, 0.3};
  const int n = static_cast<int>(w.size());
  std::vector<double> mean_count(w.size(), 0.0);
  const int trials = 20000;
  for (int seed = 0; seed < trials; ++seed) {
    std::mt19937_64 rng(static_cast<uint64_t>(seed));
    const std::vector<int> parents = lowVarianceResample(w, rng);
    REQUIRE(static_cast<int>(parents.size()) == n);
    std::vector<int> count(w.size(), 0);
    for (int p : parents) ++count[static_cast<size_t>(p)];
    for (size_t i = 0; i < w.size(); ++i) {
      CHECK(count[i] >= static_cast<int>(std::floor(n * w[i])));
      CHECK(count[i] <= static_cast<int>(std::ceil(n * w[i])));
      mean_count[i] += static_cast<double>(count[i]) / trials;
    }
  }
  for (size_t i = 0; i < w.size(); ++i) CHECK(mean_count[i] == Approx(n * w[i]).margin(0.02));
}

TEST_CASE("effective sample size is N for equal weights and 1 for one particle holding all") {
  CHECK(effectiveSampleSize({0.25, 0.25, 0.25, 0.25}) == Approx(4.0));
  CHECK(effectiveSampleSize({0.0, 1.0, 0.0}) == Approx(1.0));
  std::mt19937_64 rng(1);
  CHECK(lowVarianceResample({0.0, 0.0, 1.0}, rng) == std::vector<int>{2, 2, 2});
}

}  // namespace cairn::particle_slam
