#include "eval/error_stats.h"

#include <algorithm>
#include <cmath>

namespace cairn::eval {

ErrorStats errorStats(const std::vector<double>& values) {
  ErrorStats stats;
  stats.count = values.size();
  if (values.empty()) return stats;
  double sum = 0;
  for (double v : values) sum += v;
  stats.mean = sum / static_cast<double>(values.size());
  double squares = 0;
  for (double v : values) squares += (v - stats.mean) * (v - stats.mean);
  stats.std = std::sqrt(squares / static_cast<double>(values.size()));
  stats.max = *std::max_element(values.begin(), values.end());
  return stats;
}

}  // namespace cairn::eval
