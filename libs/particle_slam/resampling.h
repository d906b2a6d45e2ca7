#pragma once

#include <random>
#include <vector>

namespace cairn::particle_slam {

// 1 / sum(w^2) of normalised weights: N when all are equal, 1 when one holds all.
double effectiveSampleSize(const std::vector<double>& normalized_weights);

// Low-variance (systematic) resampling: one uniform draw r in [0, 1/N) and the N
// pointers r + m/N into the cumulative weights. Returns N parent indices in ascending
// order; particle i is drawn floor(N w_i) or ceil(N w_i) times, so the counts are unbiased
// (E[count_i] = N w_i) with the least variance. Weights need not be normalised.
std::vector<int> lowVarianceResample(const std::vector<double>& weights, std::mt19937_64& rng);

}  // namespace cairn::particle_slam
