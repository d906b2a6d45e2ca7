#include "mapping/overlapping_submaps_trimmer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <unordered_map>

namespace cairn::mapping {

std::vector<int> findSubmapsToTrim(const std::vector<PlacedSubmap>& submaps, const OverlappingSubmapsTrimmerOptions& options,
                                   double resolution_m) {
  // Global cell -> the ids of the submaps that know it (each once).
  std::unordered_map<uint64_t, std::vector<int>> coverage;
  const double inverse = 1.0 / resolution_m;
  for (const PlacedSubmap& placed : submaps) {
    const ProbabilityGrid& grid = placed.submap->grid();
    const Eigen::Matrix2d R = placed.T_global_submap.rotation();
    const Eigen::Vector2d t = placed.T_global_submap.translation();
    const int id = placed.submap->id();
    for (int y = 0; y < grid.height(); ++y) {
      for (int x = 0; x < grid.width(); ++x) {
        const Eigen::Array2i cell(x, y);
        if (!grid.isKnown(cell)) continue;
        const Eigen::Vector2d center = t + R * grid.cellCenter(cell).cast<double>();
        const auto gx = static_cast<int64_t>(std::floor(center.x() * inverse));
        const auto gy = static_cast<int64_t>(std::floor(center.y() * inverse));
        std::vector<int>& ids = coverage[(static_cast<uint64_t>(gx) << 32) | static_cast<uint32_t>(gy)];
        if (ids.empty() || ids.back() != id) ids.push_back(id);  // a submap's cells come together
      }
    }
  }
  std::unordered_map<int, long> credited;
  const auto fresh = static_cast<size_t>(options.fresh_submaps_count);
  for (auto& [cell, ids] : coverage) {
    if (ids.size() > fresh) {
      std::partial_sort(ids.begin(), ids.begin() + static_cast<long>(fresh), ids.end(), std::greater<>());
      ids.resize(fresh);
    }
    for (int id : ids) ++credited[id];
  }
  const double cell_area_m2 = resolution_m * resolution_m;
  std::vector<int> trim;
  for (const PlacedSubmap& placed : submaps) {
    const auto it = credited.find(placed.submap->id());
    const long cells = it == credited.end() ? 0 : it->second;
    if (static_cast<double>(cells) * cell_area_m2 < options.min_covered_area_m2) trim.push_back(placed.submap->id());
  }
  std::sort(trim.begin(), trim.end());
  return trim;
}

std::shared_ptr<const Submap> trimmedStub(const Submap& submap) {
  const ProbabilityGrid& grid = submap.grid();
  ProbabilityGrid empty(grid.options(), grid.origin(), 1, 1, {0.f}, false);
  return std::make_shared<const Submap>(submap.id(), submap.T_local_submap(), std::move(empty), submap.numRangeData(),
                                        submap.finished());
}

}  // namespace cairn::mapping
