#include "fusion/fusion_options.h"

#include <algorithm>

namespace cairn::fusion {
namespace {

bool allAtLeast(const std::vector<double>& values, double lo) {
  return std::all_of(values.begin(), values.end(), [lo](double v) { return v >= lo; });
}

}  // namespace

bool FilterOptions::isValid(std::string* error) const {
  if (!allAtLeast(process_noise_density, 0.0)) {
    *error = "process_noise_density: every density must be >= 0";
    return false;
  }
  if (!allAtLeast(initial_variance, 1e-12)) {
    *error = "initial_variance: every variance must be > 0";
    return false;
  }
  return true;
}

bool InputOptions::isValid(std::string* error) const {
  if (!allAtLeast(variances, 1e-12)) {
    *error = "variances: every variance must be > 0";
    return false;
  }
  return true;
}

}  // namespace cairn::fusion
