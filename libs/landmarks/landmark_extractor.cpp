#include "landmarks/landmark_extractor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/angles.h"
#include "core/options_check.h"

namespace cairn::landmarks {
namespace {

struct Beam {
  bool valid = false;
  double range = 0.0;
  double angle = 0.0;
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
};

struct Cluster {
  size_t first = 0;  // index into the (rotated) beam order
  size_t size = 0;
};

// A sweep that closes on itself: its first beam follows its last. The span is summed beam to
// beam, so that angles wrapped to [-pi, pi) part-way through count too.
bool isFullTurn(const LaserScan& scan) {
  if (scan.size() < 3) return false;
  const double step = std::abs(angleDiff(scan.angles_rad[1], scan.angles_rad[0]));
  double span = 0.0;
  for (size_t i = 1; i < scan.size(); ++i) span += std::abs(angleDiff(scan.angles_rad[i], scan.angles_rad[i - 1]));
  return span + 1.5 * step >= 2.0 * kPi;
}

double meanAngle(double a, double b) { return wrapAngle(a + 0.5 * angleDiff(b, a)); }

}  // namespace

bool LandmarkExtractorOptions::isValid(std::string* error) const {
  if (min_range_m >= max_range_m) {
    *error = "min_range_m must be below max_range_m";
    return false;
  }
  if (min_diameter_m >= max_diameter_m) {
    *error = "min_diameter_m must be below max_diameter_m";
    return false;
  }
  return true;
}

LandmarkScan extractLandmarks(const LaserScan& scan, const LandmarkExtractorOptions& options, ExtractorCounts* counts) {
  options::check(options, "landmark extractor options");  // options built in code are checked as a config is
  ExtractorCounts local;
  ExtractorCounts& c = counts ? *counts : local;
  c = ExtractorCounts{};
  LandmarkScan out;
  out.utime = scan.utime;
  out.T_base_sensor = options.mount_xyyaw.pose();
  out.max_range_m = std::min<double>(options.max_range_m, scan.range_max_m);
  const size_t n = scan.size();
  if (n < 2 || scan.angles_rad.size() != n) return out;
  const bool full_turn = isFullTurn(scan);
  const double step = std::abs(angleDiff(scan.angles_rad[1], scan.angles_rad[0]));
  out.min_bearing_rad = full_turn ? -kPi : std::min(scan.angles_rad.front(), scan.angles_rad.back());
  out.max_bearing_rad = full_turn ? kPi : std::max(scan.angles_rad.front(), scan.angles_rad.back());

  std::vector<Beam> beams(n);
  for (size_t i = 0; i < n; ++i) {
    Beam& b = beams[i];
    b.angle = scan.angles_rad[i];
    b.valid = scan.isValid(i) && scan.ranges_m[i] >= options.min_range_m && scan.ranges_m[i] <= options.max_range_m;
    b.range = b.valid ? scan.ranges_m[i] : std::numeric_limits<double>::infinity();
    if (b.valid) b.p = b.range * Eigen::Vector2d(std::cos(b.angle), std::sin(b.angle));
  }
  auto joined = [&](size_t i, size_t j) {
    return beams[i].valid && beams[j].valid && (beams[i].p - beams[j].p).norm() < options.cluster_gap_m;
  };
  // A full turn is walked from a break, so that no object straddles the start.
  size_t start = 0;
  if (full_turn) {
    while (start < n && joined((start + n - 1) % n, start)) ++start;
    if (start == n) return out;  // one closed ring of returns: nothing stands free
  }
  auto at = [&](size_t k) -> const Beam& { return beams[(start + k) % n]; };
  auto index = [&](size_t k) { return (start + k) % n; };

  std::vector<Cluster> clusters;
  for (size_t k = 0; k < n;) {
    if (!at(k).valid) {
      ++k;
      continue;
    }
    Cluster cluster{k, 1};
    while (k + cluster.size < n && joined(index(k + cluster.size - 1), index(k + cluster.size))) ++cluster.size;
    clusters.push_back(cluster);
    k += cluster.size;
  }
  for (const Cluster& cluster : clusters) {
    ++c.clusters;
    const Beam& first = at(cluster.first);
    const Beam& last = at(cluster.first + cluster.size - 1);
    double nearest = std::numeric_limits<double>::infinity(), sum = 0.0, brightest = 0.0;
    for (size_t k = cluster.first; k < cluster.first + cluster.size; ++k) {
      nearest = std::min(nearest, at(k).range);
      sum += at(k).range;
      if (!scan.intensities.empty()) brightest = std::max<double>(brightest, scan.intensities[index(k)]);
    }
    const double mean_range = sum / static_cast<double>(cluster.size);
    // The silhouette reaches half a beam beyond each edge return, on average.
    const double diameter = (first.p - last.p).norm() + mean_range * step;
    if (static_cast<int>(cluster.size) < options.min_points || diameter < options.min_diameter_m) {
      ++c.too_small;
      continue;
    }
    if (diameter > options.max_diameter_m) {
      ++c.too_large;
      continue;
    }
    const bool at_edge = !full_turn && (cluster.first == 0 || cluster.first + cluster.size == n);
    auto behind = [&](size_t k) { return !at(k).valid || at(k).range > nearest + options.depth_jump_m; };
    if (at_edge || !behind((cluster.first + n - 1) % n) || !behind((cluster.first + cluster.size) % n)) {
      ++c.not_free;
      continue;
    }
    if (options.min_intensity > 0.0 && brightest < options.min_intensity) {
      ++c.too_dim;
      continue;
    }
    LandmarkObservation o;
    o.z.range_m = mean_range + kPi / 8.0 * diameter;
    o.z.bearing_rad = meanAngle(first.angle, last.angle);
    o.range_sigma_m = options.range_sigma_m;
    o.bearing_sigma_rad = options.bearing_sigma_rad;
    o.diameter_m = diameter;
    out.observations.push_back(o);
  }
  return out;
}

}  // namespace cairn::landmarks
