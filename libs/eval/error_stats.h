#pragma once

#include <cstddef>
#include <vector>

namespace cairn::eval {

// Mean, population standard deviation and maximum of a set of errors.
struct ErrorStats {
  double mean = 0;
  double std = 0;
  double max = 0;
  size_t count = 0;
};

ErrorStats errorStats(const std::vector<double>& values);

}  // namespace cairn::eval
