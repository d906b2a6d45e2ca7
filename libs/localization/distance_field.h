#pragma once

#include <vector>

#include "localization/localization_map.h"

namespace cairn::localization {

// Per cell of a map, the Euclidean distance (cell centre to cell centre) to the nearest
// occupied cell, capped at max_distance_m. Exact: Felzenszwalb and Huttenlocher's
// two-pass squared-distance transform, O(cells).
class DistanceField {
 public:
  DistanceField(const LocalizationMap& map, double max_distance_m);

  int width() const { return width_; }
  int height() const { return height_; }
  double maxDistance() const { return max_distance_m_; }
  // max_distance_m outside the map.
  double at(int x, int y) const {
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return max_distance_m_;
    return distances_[static_cast<size_t>(y) * width_ + x];
  }
  const std::vector<float>& distances() const { return distances_; }

 private:
  int width_;
  int height_;
  double max_distance_m_;
  std::vector<float> distances_;
};

}  // namespace cairn::localization
