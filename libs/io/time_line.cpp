#include "io/time_line.h"

#include <algorithm>
#include <cstdint>

namespace cairn::io {

std::vector<size_t> longestNonDecreasing(const std::vector<int64_t>& stamps) {
  // Patience sorting: tails[k] is the index that ends the best run of length k + 1 so far.
  std::vector<size_t> tails;
  std::vector<size_t> parent(stamps.size(), SIZE_MAX);
  for (size_t i = 0; i < stamps.size(); ++i) {
    const auto it = std::upper_bound(tails.begin(), tails.end(), stamps[i],
                                     [&](int64_t t, size_t index) { return t < stamps[index]; });
    if (it != tails.begin()) parent[i] = *std::prev(it);
    if (it == tails.end()) {
      tails.push_back(i);
    } else {
      *it = i;
    }
  }
  std::vector<size_t> run;
  for (size_t i = tails.empty() ? SIZE_MAX : tails.back(); i != SIZE_MAX; i = parent[i]) run.push_back(i);
  std::reverse(run.begin(), run.end());
  return run;
}

}  // namespace cairn::io
