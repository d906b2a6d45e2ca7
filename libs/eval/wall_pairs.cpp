#include "eval/wall_pairs.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "eval/map_cells.h"

namespace cairn::eval {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

// Where two parallel-ish walls overlap, in the first wall's coordinates.
struct Overlap {
  double t0 = 0, t1 = 0;  // along the first wall
  double separation_m = 0;  // signed, along the first wall's normal, at the middle
  double length() const { return t1 - t0; }
};

// Overlap of b's cells with a's extent; none below min_overlap of the shorter wall.
std::optional<Overlap> overlapOf(const Wall& a, const Wall& b, double resolution_m, double min_overlap) {
  const double b0 = a.along(b.at(b.t_min_m)), b1 = a.along(b.at(b.t_max_m));
  Overlap o;
  o.t0 = std::max(a.t_min_m, std::min(b0, b1));
  o.t1 = std::min(a.t_max_m, std::max(b0, b1));
  const double shorter = std::min(a.length(resolution_m), b.length(resolution_m));
  if (o.length() + resolution_m < min_overlap * shorter) return std::nullopt;
  // b's line where a's normal through the overlap's middle meets it.
  const Eigen::Vector2d p = a.at(0.5 * (o.t0 + o.t1));
  const double denom = b.normal().dot(a.normal());
  if (std::abs(denom) < 1e-6) return std::nullopt;
  o.separation_m = -b.offset(p) / denom;
  return o;
}

// The point on b's line reached from a's line at station t along a's normal.
Eigen::Vector2d across(const Wall& a, const Wall& b, double t) {
  const Eigen::Vector2d p = a.at(t);
  return p + a.normal() * (-b.offset(p) / b.normal().dot(a.normal()));
}

int8_t cellAt(const core::GridMap& map, const Eigen::Vector2d& p) {
  const Eigen::Array2i c = map.cellOf(p.x(), p.y());
  return map.contains(c.x(), c.y()) ? map.at(c.x(), c.y()) : int8_t{-1};
}

// Share of stations (one per cell along the overlap) where `free_at(station)` holds.
template <class FreeAt> double stationShare(const Overlap& o, double resolution_m, const FreeAt& free_at) {
  const int n = std::max(1, static_cast<int>(std::floor(o.length() / resolution_m)) + 1);
  int hits = 0;
  for (int i = 0; i < n; ++i) hits += free_at(n == 1 ? 0.5 * (o.t0 + o.t1) : o.t0 + o.length() * i / (n - 1));
  return static_cast<double>(hits) / n;
}

// True if a third wall parallel to a lies between a and b over their overlap.
bool somethingBetween(const std::vector<Wall>& walls, size_t i, size_t j, const Overlap& o, double resolution_m,
                      const WallPairOptions& options) {
  const Wall& a = walls[i];
  const double max_angle = options.max_angle_deg / kDegPerRad;
  for (size_t k = 0; k < walls.size(); ++k) {
    if (k == i || k == j || angleBetweenRad(a.direction, walls[k].direction) > max_angle) continue;
    const auto ok = overlapOf(a, walls[k], resolution_m, 0.0);
    if (!ok || ok->t1 < o.t0 || ok->t0 > o.t1) continue;
    const double s = ok->separation_m / o.separation_m;  // 0..1 between a and b
    if (s > 1e-6 && s < 1 - 1e-6) return true;
  }
  return false;
}

}  // namespace

bool WallPairOptions::isValid(std::string* error) const {
  if (!(max_angle_deg > 0 && max_angle_deg < 45)) {
    *error = "max_angle_deg must be in (0, 45)";
  } else if (!(min_overlap >= 0 && min_overlap <= 1)) {
    *error = "min_overlap must be in [0, 1]";
  } else if (!(min_blur_cells >= 1 && min_blur_cells <= 100)) {
    *error = "min_blur_cells must be in [1, 100]";
  } else if (!(max_blur_m > 0 && max_blur_m <= 10)) {
    *error = "max_blur_m must be in (0, 10] m";
  } else if (!(max_opposite_m > max_blur_m && max_opposite_m <= 1000)) {
    *error = "max_opposite_m must be above max_blur_m and at most 1000 m";
  } else {
    return true;
  }
  return false;
}

std::vector<WallPair> findWallPairs(const core::GridMap& map, const std::vector<Wall>& walls,
                                    const WallPairOptions& options) {
  std::vector<WallPair> pairs;
  const double res = map.resolution_m;
  const double max_angle = options.max_angle_deg / kDegPerRad;
  for (size_t i = 0; i < walls.size(); ++i) {
    for (size_t j = i + 1; j < walls.size(); ++j) {
      const Wall &a = walls[i], &b = walls[j];
      const double angle = angleBetweenRad(a.direction, b.direction);
      if (angle > max_angle) continue;
      const auto o = overlapOf(a, b, res, options.min_overlap);
      if (!o) continue;
      const double separation = std::abs(o->separation_m);
      const bool blur_range = separation >= options.min_blur_cells * res - 1e-9 && separation <= options.max_blur_m;
      const bool opposite_range = separation > options.max_blur_m && separation <= options.max_opposite_m;
      if (!blur_range && !opposite_range) continue;
      if (somethingBetween(walls, i, j, *o, res, options)) continue;
      const Eigen::Vector2d n = a.normal() * (o->separation_m > 0 ? 1.0 : -1.0);
      double seen = 0;
      if (blur_range) {
        // Any free cell strictly between the lines (one cell in from each).
        seen = stationShare(*o, res, [&](double t) {
          const Eigen::Vector2d p = a.at(t), q = across(a, b, t);
          const double gap = (q - p).norm();
          for (double s = res; s <= gap - res + 1e-9; s += 0.5 * res) {
            if (isFreeCell(cellAt(map, p + n * s))) return true;
          }
          return false;
        });
      } else {
        seen = stationShare(*o, res, [&](double t) { return isFreeCell(cellAt(map, 0.5 * (a.at(t) + across(a, b, t)))); });
      }
      if (seen < 0.5) continue;
      const double middle_t = 0.5 * (o->t0 + o->t1);
      pairs.push_back({blur_range ? PairKind::kDoubled : PairKind::kOpposite, static_cast<int>(i), static_cast<int>(j),
                       separation, angle * kDegPerRad, o->length() + res,
                       0.5 * (a.at(middle_t) + across(a, b, middle_t)), seen});
    }
  }
  return pairs;
}

}  // namespace cairn::eval
