#include "eval/wall_lines.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <opencv2/imgproc.hpp>

#include "eval/map_cells.h"

namespace cairn::eval {
namespace {

// A line in cell coordinates (x = column, y = row, cell centres at integers).
struct CellLine {
  Eigen::Vector2d point, direction;
};

using Cells = std::vector<cv::Point>;

// The pool's cells within band of `line` whose position along it lies in [t0, t1], found by
// walking the line's dominant axis (so a long line costs its length, not the image's area).
Cells gather(const cv::Mat1b& pool, const CellLine& line, double t0, double t1, double band) {
  const Eigen::Vector2d normal(-line.direction.y(), line.direction.x());
  const bool along_x = std::abs(line.direction.x()) >= std::abs(line.direction.y());
  const int u_size = along_x ? pool.cols : pool.rows, v_size = along_x ? pool.rows : pool.cols;
  const double du = along_x ? line.direction.x() : line.direction.y();
  const double dv = along_x ? line.direction.y() : line.direction.x();
  const double pu = along_x ? line.point.x() : line.point.y(), pv = along_x ? line.point.y() : line.point.x();
  // t in [t0, t1] as a range of u (du != 0: it is the larger component of a unit vector).
  const double ua = pu + t0 * du, ub = pu + t1 * du;
  const int u0 = std::max(0, static_cast<int>(std::floor(std::max(-1.0, std::min(ua, ub) - band))));
  const int u1 = std::min(u_size - 1, static_cast<int>(std::ceil(std::min<double>(u_size, std::max(ua, ub) + band))));
  const double half = band / std::abs(du) + 1;
  Cells cells;
  for (int u = u0; u <= u1; ++u) {
    const double v_line = pv + (u - pu) * dv / du;
    const int v0 = std::max(0, static_cast<int>(std::floor(std::max(-1.0, v_line - half))));
    const int v1 = std::min(v_size - 1, static_cast<int>(std::ceil(std::min<double>(v_size, v_line + half))));
    for (int v = v0; v <= v1; ++v) {
      const int x = along_x ? u : v, y = along_x ? v : u;
      if (!pool(y, x)) continue;
      const Eigen::Vector2d d = Eigen::Vector2d(x, y) - line.point;
      const double t = line.direction.dot(d);
      if (std::abs(normal.dot(d)) <= band + 1e-9 && t >= t0 - 1e-9 && t <= t1 + 1e-9) cells.emplace_back(x, y);
    }
  }
  return cells;
}

// Total least squares; the direction points into the upper half plane (angle in [0, pi)).
CellLine fit(const Cells& cells) {
  cv::Vec4f l;
  cv::fitLine(cells, l, cv::DIST_L2, 0, 0.01, 0.01);
  Eigen::Vector2d direction(l[0], l[1]);
  direction.normalize();
  if (direction.y() < 0 || (direction.y() == 0 && direction.x() < 0)) direction = -direction;
  return {{l[2], l[3]}, direction};
}

// Runs of cells along `line` (sorted by position) split where the gap exceeds max_gap, with
// each run's extent along the line.
std::vector<Cells> runsAlong(const Cells& cells, const CellLine& line, double max_gap,
                             std::vector<std::pair<double, double>>* extents = nullptr) {
  std::vector<std::pair<double, cv::Point>> sorted;
  for (const auto& c : cells) sorted.emplace_back(line.direction.dot(Eigen::Vector2d(c.x, c.y) - line.point), c);
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) {
    return a.first < b.first ||
           (a.first == b.first && (a.second.y < b.second.y || (a.second.y == b.second.y && a.second.x < b.second.x)));
  });
  std::vector<Cells> runs;
  for (size_t i = 0; i < sorted.size(); ++i) {
    if (i == 0 || sorted[i].first - sorted[i - 1].first > max_gap + 1e-9) {
      runs.emplace_back();
      if (extents) extents->emplace_back(sorted[i].first, sorted[i].first);
    }
    runs.back().push_back(sorted[i].second);
    if (extents) extents->back().second = sorted[i].first;
  }
  return runs;
}

// The runs of pool cells along `line` that reach the proposal from a to b.
Cells reaching(const cv::Mat1b& pool, const CellLine& line, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
               const WallOptions& o) {
  const double ta = line.direction.dot(a - line.point), tb = line.direction.dot(b - line.point);
  const double lo = std::min(ta, tb) - o.max_gap_cells, hi = std::max(ta, tb) + o.max_gap_cells;
  const double far = static_cast<double>(pool.rows + pool.cols);
  std::vector<std::pair<double, double>> extents;
  const auto runs = runsAlong(gather(pool, line, -far, far, o.band_cells), line, o.max_gap_cells, &extents);
  Cells cells;
  for (size_t i = 0; i < runs.size(); ++i) {
    if (extents[i].second >= lo && extents[i].first <= hi) cells.insert(cells.end(), runs[i].begin(), runs[i].end());
  }
  return cells;
}

// Gathers about the proposal's line and refits until the cells stop changing.
Cells grow(const cv::Mat1b& pool, const Eigen::Vector2d& a, const Eigen::Vector2d& b, const WallOptions& o) {
  Cells cells = reaching(pool, {a, (b - a).normalized()}, a, b, o);
  for (int round = 0; round < 10 && cells.size() >= 2; ++round) {
    Cells next = reaching(pool, fit(cells), a, b, o);
    if (next.size() == cells.size()) return next;
    cells = std::move(next);
  }
  return cells;
}

Wall toWall(const core::GridMap& map, const Cells& cells) {
  const CellLine line = fit(cells);
  Wall wall;
  wall.direction = line.direction;
  for (const auto& c : cells) wall.cells.push_back(map.cellCenter(c.x, c.y));
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const auto& p : wall.cells) sum += p;
  wall.centroid = sum / static_cast<double>(wall.cells.size());
  double sq = 0;
  wall.t_min_m = kInfinity;
  wall.t_max_m = -kInfinity;
  for (const auto& p : wall.cells) {
    sq += wall.offset(p) * wall.offset(p);
    wall.t_min_m = std::min(wall.t_min_m, wall.along(p));
    wall.t_max_m = std::max(wall.t_max_m, wall.along(p));
  }
  wall.rms_m = std::sqrt(sq / static_cast<double>(wall.cells.size()));
  return wall;
}

}  // namespace

bool WallOptions::isValid(std::string* error) const {
  if (!(min_length_m > 0 && min_length_m <= 1000)) {
    *error = "min_length_m must be in (0, 1000] m";
  } else if (!(band_cells >= 0.5 && band_cells <= 20)) {
    *error = "band_cells must be in [0.5, 20]";
  } else if (!(max_gap_cells >= 1 && max_gap_cells <= 1000)) {
    *error = "max_gap_cells must be in [1, 1000]";
  } else {
    return true;
  }
  return false;
}

double Wall::angleRad() const { return std::atan2(direction.y(), direction.x()); }

double angleBetweenRad(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized()))));
}

std::vector<Wall> extractWalls(const core::GridMap& map, const WallOptions& options) {
  std::vector<Wall> walls;
  if (map.empty()) return walls;
  cv::Mat1b pool = cellMask(map, isOccupiedCell);
  const double min_length_cells = options.min_length_m / map.resolution_m;
  const int votes = std::max(5, static_cast<int>(std::lround(0.5 * min_length_cells)));
  for (bool found = true; found;) {
    found = false;
    std::vector<cv::Vec4i> proposals;
    cv::HoughLinesP(pool, proposals, 1.0, CV_PI / 360, votes, std::max(2.0, min_length_cells - 1), options.max_gap_cells);
    const auto length = [](const cv::Vec4i& s) { return std::hypot(s[2] - s[0], s[3] - s[1]); };
    std::stable_sort(proposals.begin(), proposals.end(),
                     [&](const cv::Vec4i& a, const cv::Vec4i& b) { return length(a) > length(b); });
    for (const auto& s : proposals) {
      const Eigen::Vector2d a(s[0], s[1]), b(s[2], s[3]);
      if ((b - a).norm() < 1e-9) continue;
      const Cells cells = grow(pool, a, b, options);
      if (cells.size() < 2) continue;
      for (const Cells& piece : runsAlong(cells, fit(cells), options.max_gap_cells)) {
        if (piece.size() < 2) continue;
        Wall wall = toWall(map, piece);
        if (wall.length(map.resolution_m) < options.min_length_m - 1e-9) continue;
        for (const auto& c : piece) pool(c.y, c.x) = 0;
        walls.push_back(std::move(wall));
        found = true;
      }
    }
  }
  return walls;
}

}  // namespace cairn::eval
