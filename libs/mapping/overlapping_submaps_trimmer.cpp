#include "mapping/overlapping_submaps_trimmer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace cairn::mapping {

namespace {

// A submap's known cells, as global cell indices (floor of the cell centre / resolution).
template <class F> void forEachKnownCell(const PlacedSubmap& placed, double inverse_resolution, F f) {
  const ProbabilityGrid& grid = placed.submap->grid();
  const Eigen::Matrix2d R = placed.T_global_submap.rotation();
  const Eigen::Vector2d t = placed.T_global_submap.translation();
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const Eigen::Array2i cell(x, y);
      if (!grid.isKnown(cell)) continue;
      const Eigen::Vector2d center = (t + R * grid.cellCenter(cell).cast<double>()) * inverse_resolution;
      f(static_cast<int64_t>(std::floor(center.x())), static_cast<int64_t>(std::floor(center.y())));
    }
  }
}

}  // namespace

std::vector<int> findSubmapsToTrim(const std::vector<PlacedSubmap>& input, const OverlappingSubmapsTrimmerOptions& options,
                                   double resolution_m) {
  if (input.empty()) return {};
  std::vector<PlacedSubmap> submaps = input;  // oldest first
  std::sort(submaps.begin(), submaps.end(),
            [](const PlacedSubmap& a, const PlacedSubmap& b) { return a.submap->id() < b.submap->id(); });
  const double inverse = 1.0 / resolution_m;
  // Per global cell, the `fresh` newest submaps that know it (by index into `submaps`; -1
  // none), in 64 x 64-cell tiles made as cells are first known: memory follows the area
  // mapped. Submaps come oldest first, so each one pushes a cell's oldest out.
  constexpr int64_t kTile = 64;
  const auto fresh = static_cast<size_t>(options.fresh_submaps_count);
  std::unordered_map<uint64_t, std::vector<int>> tiles;
  for (size_t k = 0; k < submaps.size(); ++k) {
    forEachKnownCell(submaps[k], inverse, [&](int64_t x, int64_t y) {
      const int64_t tx = x >= 0 ? x / kTile : (x + 1) / kTile - 1;
      const int64_t ty = y >= 0 ? y / kTile : (y + 1) / kTile - 1;
      std::vector<int>& tile = tiles[(static_cast<uint64_t>(tx) << 32) | static_cast<uint32_t>(ty)];
      if (tile.empty()) tile.assign(static_cast<size_t>(kTile * kTile) * fresh, -1);
      const auto in_tile = static_cast<size_t>((y - ty * kTile) * kTile + (x - tx * kTile));
      int* cell = &tile[in_tile * fresh];
      if (cell[fresh - 1] == static_cast<int>(k)) return;  // this submap's cell already
      std::copy(cell + 1, cell + fresh, cell);
      cell[fresh - 1] = static_cast<int>(k);
    });
  }
  std::vector<long> credited(submaps.size(), 0);
  for (const auto& [key, tile] : tiles) {
    for (int k : tile) {
      if (k >= 0) ++credited[static_cast<size_t>(k)];
    }
  }
  std::vector<int> trim;
  const double cell_area_m2 = resolution_m * resolution_m;
  for (size_t k = 0; k < submaps.size(); ++k) {
    if (static_cast<double>(credited[k]) * cell_area_m2 < options.min_covered_area_m2) trim.push_back(submaps[k].submap->id());
  }
  return trim;
}

std::shared_ptr<const Submap> trimmedStub(const Submap& submap) {
  const ProbabilityGrid& grid = submap.grid();
  ProbabilityGrid empty(grid.options(), grid.origin(), 1, 1, {0.f}, false);
  return std::make_shared<const Submap>(submap.id(), submap.T_local_submap(), std::move(empty), submap.numRangeData(),
                                        submap.finished());
}

}  // namespace cairn::mapping
