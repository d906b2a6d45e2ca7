#include "particle_slam/scan_matcher.h"

#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "core/angles.h"
#include "mapping/point_to_line.h"

namespace cairn::particle_slam {

MatchScan makeMatchScan(const mapping::RangeData& scan_base, double max_usable_range_m, int beam_skip,
                        double resolution_m) {
  MatchScan scan;
  const Eigen::Vector2d origin = scan_base.origin.cast<double>();
  int index = 0;
  for (const Eigen::Vector2f& point : scan_base.returns) {
    if (index++ % (beam_skip + 1) != 0) continue;
    const Eigen::Vector2d end = point.cast<double>();
    const Eigen::Vector2d ray = end - origin;
    const double range = ray.norm();
    if (range > max_usable_range_m || range <= resolution_m) continue;
    scan.ends.push_back(end);
    scan.frees.push_back(end - ray * (resolution_m / range));
  }
  return scan;
}

template <bool kLikelihood>
ScoreAndLikelihood ScanMatcher::evaluate(const CowGrid& grid, const Pose2& T, const MatchScan& scan) const {
  ScoreAndLikelihood out;
  const double c = std::cos(T.yaw()), s = std::sin(T.yaw());
  const double inv_sigma = 1.0 / options_.sigma;
  const double inv_lsigma = 1.0 / options_.likelihood_sigma;
  const double no_hit = options_.null_likelihood * inv_lsigma;
  const float threshold = static_cast<float>(options_.fullness_threshold);
  const int k = options_.kernel_size;
  const double half = 0.5 * grid.resolution();
  for (size_t i = 0; i < scan.ends.size(); ++i) {
    const Eigen::Vector2d& e = scan.ends[i];
    const Eigen::Vector2d& f = scan.frees[i];
    const Eigen::Vector2d hit(T.x() + c * e.x() - s * e.y(), T.y() + s * e.x() + c * e.y());
    const Eigen::Vector2d free(T.x() + c * f.x() - s * f.y(), T.y() + s * f.x() + c * f.y());
    const Eigen::Array2i ihit = grid.cellIndex(hit);
    const Eigen::Array2i dfree = grid.cellIndex(free) - ihit;
    double best = std::numeric_limits<double>::max();
    bool found = false;
    auto consider = [&](int x, int y, const Cell& cell) {
      if (static_cast<float>(cell.hits) <= threshold * static_cast<float>(cell.visits)) return;
      const Cell& front = grid.cell(x + dfree.x(), y + dfree.y());
      if (front.hits > 0 && static_cast<float>(front.hits) > threshold * static_cast<float>(front.visits)) return;
      const double mx = (x * grid.resolution() + half) + cell.sum_dx / cell.hits;
      const double my = (y * grid.resolution() + half) + cell.sum_dy / cell.hits;
      const double d2 = (hit.x() - mx) * (hit.x() - mx) + (hit.y() - my) * (hit.y() - my);
      if (d2 < best) {
        best = d2;
        found = true;
      }
    };
    const int x0 = ihit.x() - k, x1 = ihit.x() + k, y0 = ihit.y() - k, y1 = ihit.y() + k;
    constexpr int kBits = CowGrid::kTileBits;
    if ((x0 >> kBits) == (x1 >> kBits) && (y0 >> kBits) == (y1 >> kBits)) {
      // The whole kernel in one tile: one lookup, and none at all for an empty tile.
      const CowGrid::Tile* tile = grid.tileAt(x0, y0);
      if (tile != nullptr) {
        for (int y = y0; y <= y1; ++y) {
          const Cell* row = &tile->cells[static_cast<size_t>((y & CowGrid::kTileMask) * CowGrid::kTileSize)];
          for (int x = x0; x <= x1; ++x) {
            const Cell& cell = row[x & CowGrid::kTileMask];
            if (cell.hits > 0) consider(x, y, cell);
          }
        }
      }
    } else {
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
          const Cell& cell = grid.cell(x, y);
          if (cell.hits > 0) consider(x, y, cell);
        }
      }
    }
    if (found) {
      out.score += std::exp(-best * inv_sigma);
      ++out.num_matched;
    }
    if constexpr (kLikelihood) out.log_likelihood += found ? -best * inv_lsigma : no_hit;
  }
  return out;
}

double ScanMatcher::score(const CowGrid& grid, const Pose2& T_grid_base, const MatchScan& scan) const {
  return evaluate<false>(grid, T_grid_base, scan).score;
}

ScoreAndLikelihood ScanMatcher::scoreAndLikelihood(const CowGrid& grid, const Pose2& T_grid_base,
                                                   const MatchScan& scan) const {
  return evaluate<true>(grid, T_grid_base, scan);
}

double ScanMatcher::optimize(const CowGrid& grid, const Pose2& initial, const MatchScan& scan, Pose2* best) const {
  Pose2 current = initial;
  double current_score = score(grid, current, scan);
  double best_score = -1.0;
  double ldelta = options_.linear_step_m;
  double adelta = options_.angular_step_rad;
  int refinement = 0;
  // As GMapping: climb while a neighbour improves; when none does, halve the steps.
  do {
    if (best_score >= current_score) {
      ++refinement;
      ldelta *= 0.5;
      adelta *= 0.5;
    }
    best_score = current_score;
    Pose2 best_local = current;
    const Pose2 moves[6] = {
        Pose2(current.x() + ldelta, current.y(), current.yaw()), Pose2(current.x() - ldelta, current.y(), current.yaw()),
        Pose2(current.x(), current.y() + ldelta, current.yaw()), Pose2(current.x(), current.y() - ldelta, current.yaw()),
        Pose2(current.x(), current.y(), current.yaw() + adelta), Pose2(current.x(), current.y(), current.yaw() - adelta)};
    for (const Pose2& candidate : moves) {
      const double candidate_score = score(grid, candidate, scan);
      if (candidate_score > current_score) {
        current_score = candidate_score;
        best_local = candidate;
      }
    }
    current = best_local;
  } while (current_score > best_score || refinement < options_.refinements);
  *best = current;
  return best_score;
}

bool ScanMatcher::refineToLines(const CowGrid& grid, const Pose2& initial, const MatchScan& scan,
                                const LineRefinementOptions& o, Pose2* refined) const {
  *refined = initial;
  if (o.iterations <= 0 || scan.empty()) return false;
  const float threshold = static_cast<float>(options_.fullness_threshold);
  const double r = grid.resolution();
  auto occupied = [&](const Cell& cell) {
    return cell.hits > 0 && static_cast<float>(cell.hits) > threshold * static_cast<float>(cell.visits);
  };
  auto mean = [&](int x, int y, const Cell& cell) {
    return Eigen::Vector2d((x + 0.5) * r + cell.sum_dx / cell.hits, (y + 0.5) * r + cell.sum_dy / cell.hits);
  };
  const int k = options_.kernel_size;
  const int n = o.neighbourhood_cells;
  Eigen::Vector3d x(initial.x(), initial.y(), initial.yaw());
  for (int iteration = 0; iteration < o.iterations; ++iteration) {
    const double c = std::cos(x.z()), s = std::sin(x.z());
    mapping::PointToLineSystem system;
    for (size_t i = 0; i < scan.ends.size(); ++i) {
      const Eigen::Vector2d& e = scan.ends[i];
      const Eigen::Vector2d& f = scan.frees[i];
      const Eigen::Vector2d hit(x.x() + c * e.x() - s * e.y(), x.y() + s * e.x() + c * e.y());
      const Eigen::Vector2d free(x.x() + c * f.x() - s * f.y(), x.y() + s * f.x() + c * f.y());
      const Eigen::Array2i ihit = grid.cellIndex(hit);
      const Eigen::Array2i dfree = grid.cellIndex(free) - ihit;
      // The association the score makes: the nearest occupied mean whose cell one step
      // back along the beam is not occupied.
      double best = std::numeric_limits<double>::max();
      Eigen::Array2i best_cell(0, 0);
      for (int yy = ihit.y() - k; yy <= ihit.y() + k; ++yy) {
        for (int xx = ihit.x() - k; xx <= ihit.x() + k; ++xx) {
          const Cell& cell = grid.cell(xx, yy);
          if (!occupied(cell) || occupied(grid.cell(xx + dfree.x(), yy + dfree.y()))) continue;
          const double d2 = (hit - mean(xx, yy, cell)).squaredNorm();
          if (d2 < best) {
            best = d2;
            best_cell = Eigen::Array2i(xx, yy);
          }
        }
      }
      if (best == std::numeric_limits<double>::max()) continue;
      // The line through the occupied means around it.
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      Eigen::Matrix2d outer = Eigen::Matrix2d::Zero();
      int count = 0;
      for (int yy = best_cell.y() - n; yy <= best_cell.y() + n; ++yy) {
        for (int xx = best_cell.x() - n; xx <= best_cell.x() + n; ++xx) {
          const Cell& cell = grid.cell(xx, yy);
          if (!occupied(cell)) continue;
          const Eigen::Vector2d m = mean(xx, yy, cell);
          sum += m;
          outer += m * m.transpose();
          ++count;
        }
      }
      if (count < 3) continue;
      const Eigen::Vector2d centroid = sum / count;
      const Eigen::Matrix2d covariance = outer / count - centroid * centroid.transpose();
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(covariance);
      // A line, not a blob: the spread across it well below the spread along it.
      if (!(eigen.eigenvalues()(0) < 0.1 * eigen.eigenvalues()(1))) continue;
      const Eigen::Vector2d normal = eigen.eigenvectors().col(0);
      const double residual = normal.dot(hit - centroid);
      if (std::abs(residual) > o.max_residual_m) continue;
      system.add(e, c, s, normal, residual, o.huber_m);
    }
    if (system.count < o.min_beams) return false;
    // Levenberg damping: a direction no line constrains (along a corridor) stays put.
    system.H.diagonal() += 1e-6 * system.H.trace() * Eigen::Vector3d::Ones();
    const Eigen::Vector3d delta = -system.H.ldlt().solve(system.g);
    if (!delta.allFinite()) return false;
    x += delta;
    if (delta.head<2>().norm() < 1e-5 && std::abs(delta.z()) < 1e-5) break;
  }
  const Pose2 result(x.x(), x.y(), x.z());
  if ((result.translation() - initial.translation()).norm() > o.max_shift_m ||
      std::abs(wrapAngle(result.yaw() - initial.yaw())) > o.max_rotation_rad) {
    return false;
  }
  *refined = result;
  return true;
}

}  // namespace cairn::particle_slam
