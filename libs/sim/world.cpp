#include "sim/world.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace cairn::sim {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Ray parameter t of the hit of o + t d with segment s, if any.
std::optional<double> intersect(const Eigen::Vector2d& o, const Eigen::Vector2d& d, const Segment& s) {
  const Eigen::Vector2d e = s.b - s.a;
  const double denom = cross(d, e);
  if (std::abs(denom) < 1e-12) return std::nullopt;
  const Eigen::Vector2d ao = s.a - o;
  const double t = cross(ao, e) / denom;
  const double u = cross(ao, d) / denom;
  if (t < 0.0 || u < 0.0 || u > 1.0) return std::nullopt;
  return t;
}

double distanceToSegment(const Eigen::Vector2d& p, const Segment& s) {
  const Eigen::Vector2d e = s.b - s.a;
  const double len2 = e.squaredNorm();
  const double u = len2 > 0 ? std::clamp((p - s.a).dot(e) / len2, 0.0, 1.0) : 0.0;
  return (s.a + u * e - p).norm();
}

// Walks the cells of a uniform grid along a ray (Amanatides & Woo). visit(ix, iy, t_exit)
// returns true to stop.
template <class Visit>
void traverseGrid(const Eigen::Vector2d& origin_in_cells, const Eigen::Vector2d& d, double max_t_cells, int nx, int ny,
                  const Visit& visit) {
  int ix = static_cast<int>(std::floor(origin_in_cells.x()));
  int iy = static_cast<int>(std::floor(origin_in_cells.y()));
  const int step_x = d.x() >= 0 ? 1 : -1;
  const int step_y = d.y() >= 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double delta_x = d.x() != 0 ? std::abs(1.0 / d.x()) : inf;
  const double delta_y = d.y() != 0 ? std::abs(1.0 / d.y()) : inf;
  double next_x = d.x() != 0 ? ((step_x > 0 ? ix + 1 - origin_in_cells.x() : origin_in_cells.x() - ix) * delta_x) : inf;
  double next_y = d.y() != 0 ? ((step_y > 0 ? iy + 1 - origin_in_cells.y() : origin_in_cells.y() - iy) * delta_y) : inf;
  double t = 0.0;
  while (t <= max_t_cells) {
    const double t_exit = std::min(next_x, next_y);
    if (ix >= 0 && iy >= 0 && ix < nx && iy < ny) {
      if (visit(ix, iy, t_exit)) return;
    } else if ((ix < 0 && step_x < 0) || (iy < 0 && step_y < 0) || (ix >= nx && step_x > 0) ||
               (iy >= ny && step_y > 0)) {
      return;  // leaving the grid for good
    }
    if (next_x < next_y) {
      t = next_x;
      next_x += delta_x;
      ix += step_x;
    } else {
      t = next_y;
      next_y += delta_y;
      iy += step_y;
    }
  }
}

}  // namespace

SegmentWorld::SegmentWorld(std::vector<Segment> segments, double cell_size_m)
    : segments_(std::move(segments)), cell_(cell_size_m) {
  if (segments_.empty()) throw std::runtime_error("a world needs at least one segment");
  min_ = max_ = segments_.front().a;
  for (const Segment& s : segments_) {
    min_ = min_.cwiseMin(s.a).cwiseMin(s.b);
    max_ = max_.cwiseMax(s.a).cwiseMax(s.b);
  }
  extent_ = {min_, max_};
  min_ -= Eigen::Vector2d::Constant(cell_);
  max_ += Eigen::Vector2d::Constant(cell_);
  nx_ = static_cast<int>(std::ceil((max_.x() - min_.x()) / cell_));
  ny_ = static_cast<int>(std::ceil((max_.y() - min_.y()) / cell_));
  cells_.resize(static_cast<size_t>(nx_ * ny_));
  for (int i = 0; i < static_cast<int>(segments_.size()); ++i) {
    const Segment& s = segments_[static_cast<size_t>(i)];
    const Eigen::Vector2d d = s.b - s.a;
    const double length = d.norm();
    // Sample densely enough that every crossed cell is marked, with a margin at corners.
    const int steps = std::max(1, static_cast<int>(std::ceil(length / (0.25 * cell_))));
    for (int k = 0; k <= steps; ++k) {
      const Eigen::Vector2d p = (s.a + d * (static_cast<double>(k) / steps) - min_) / cell_;
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
          const int cx = static_cast<int>(std::floor(p.x() + 0.3 * dx));
          const int cy = static_cast<int>(std::floor(p.y() + 0.3 * dy));
          if (cx < 0 || cy < 0 || cx >= nx_ || cy >= ny_) continue;
          auto& cell = cells_[static_cast<size_t>(cellIndex(cx, cy))];
          if (std::find(cell.begin(), cell.end(), i) == cell.end()) cell.push_back(i);
        }
      }
    }
  }
}

std::optional<double> SegmentWorld::raycast(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                                            double max_range_m, Ray ray) const {
  double best = std::numeric_limits<double>::infinity();
  traverseGrid((origin - min_) / cell_, direction, max_range_m / cell_, nx_, ny_, [&](int ix, int iy, double t_exit) {
    for (int index : cells_[static_cast<size_t>(cellIndex(ix, iy))]) {
      const Segment& s = segments_[static_cast<size_t>(index)];
      if (s.glass && ray == Ray::kLight) continue;
      if (auto t = intersect(origin, direction, s)) best = std::min(best, *t);
    }
    return best <= t_exit * cell_;  // no later cell can hold a closer hit
  });
  if (best > max_range_m) return std::nullopt;
  return best;
}

bool SegmentWorld::isFree(const Eigen::Vector2d& p, double radius_m) const {
  const Eigen::Vector2d lo = (p - min_) / cell_ - Eigen::Vector2d::Constant(radius_m / cell_ + 1);
  const Eigen::Vector2d hi = (p - min_) / cell_ + Eigen::Vector2d::Constant(radius_m / cell_ + 1);
  for (int iy = std::max(0, static_cast<int>(lo.y())); iy <= std::min(ny_ - 1, static_cast<int>(hi.y())); ++iy) {
    for (int ix = std::max(0, static_cast<int>(lo.x())); ix <= std::min(nx_ - 1, static_cast<int>(hi.x())); ++ix) {
      for (int index : cells_[static_cast<size_t>(cellIndex(ix, iy))]) {
        if (distanceToSegment(p, segments_[static_cast<size_t>(index)]) < radius_m) return false;
      }
    }
  }
  return true;
}

GridWorld::GridWorld(int width, int height, double resolution_m, Eigen::Vector2d origin, std::vector<bool> occupied)
    : width_(width), height_(height), resolution_(resolution_m), origin_(std::move(origin)), occupied_(std::move(occupied)) {
  if (width_ <= 0 || height_ <= 0 || occupied_.size() != static_cast<size_t>(width_) * static_cast<size_t>(height_)) {
    throw std::runtime_error("occupancy grid size does not match its cells");
  }
}

std::optional<double> GridWorld::raycast(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                                         double max_range_m, Ray) const {
  std::optional<double> hit;
  double t_enter = 0.0;
  traverseGrid((origin - origin_) / resolution_, direction, max_range_m / resolution_, width_, height_,
               [&](int ix, int iy, double t_exit) {
                 if (occupiedCell(ix, iy)) {
                   hit = t_enter * resolution_;
                   return true;
                 }
                 t_enter = t_exit;
                 return false;
               });
  if (hit && *hit > max_range_m) return std::nullopt;
  return hit;
}

bool GridWorld::isFree(const Eigen::Vector2d& p, double radius_m) const {
  const int r = static_cast<int>(std::ceil(radius_m / resolution_));
  const int cx = static_cast<int>(std::floor((p.x() - origin_.x()) / resolution_));
  const int cy = static_cast<int>(std::floor((p.y() - origin_.y()) / resolution_));
  for (int iy = cy - r; iy <= cy + r; ++iy) {
    for (int ix = cx - r; ix <= cx + r; ++ix) {
      if (!occupiedCell(ix, iy)) continue;
      const Eigen::Vector2d center = origin_ + resolution_ * Eigen::Vector2d(ix + 0.5, iy + 0.5);
      if ((center - p).norm() < radius_m + 0.5 * resolution_) return false;
    }
  }
  return true;
}

std::pair<Eigen::Vector2d, Eigen::Vector2d> GridWorld::bounds() const {
  return {origin_, origin_ + resolution_ * Eigen::Vector2d(width_, height_)};
}

std::vector<Segment> loadSegmentFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open world file");
  std::vector<Segment> segments;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    line = line.substr(0, line.find('#'));
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream fields(line);
    double v[4];
    std::string material, extra;
    const bool read = static_cast<bool>(fields >> v[0] >> v[1] >> v[2] >> v[3]);
    if (read) fields >> material;
    if (!read || (fields >> extra) || !(material.empty() || material == "glass") ||
        !std::all_of(v, v + 4, [](double x) { return std::isfinite(x); })) {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": expected 'x1 y1 x2 y2' in metres (optionally 'glass'), got '" +
                               line + "'");
    }
    segments.push_back({{v[0], v[1]}, {v[2], v[3]}, material == "glass"});
  }
  if (segments.empty()) throw std::runtime_error(path + ": no segments");
  return segments;
}

}  // namespace cairn::sim
