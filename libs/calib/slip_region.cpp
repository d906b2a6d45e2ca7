#include "calib/slip_region.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "calib/estimator.h"
#include "calib/wheel_effects.h"
#include "core/angles.h"

namespace cairn::calib {

namespace {

// A window's motion and residual in wheel-travel units: x, y and the heading change times
// half the track width (what each wheel rolled for it).
Eigen::Vector3d wheelUnits(const Pose2& T, double half_track_m) { return {T.x(), T.y(), T.yaw() * half_track_m}; }
Eigen::Vector3d wheelUnits(const Eigen::Vector3d& r, double half_track_m) { return {r.x(), r.y(), r.z() * half_track_m}; }

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

std::optional<Eigen::Vector4d> proposeSlipRegion(const ModelState& model, const Predictor& predictor,
                                                 const std::vector<Window>& windows, double cell_m, double min_z) {
  // Inside a slip region SLAM sees (1 - s) of the predicted motion, turns included: per
  // window, the residual against the prediction in wheel-travel units gives s by least
  // squares (s = -<r, P> / |P|^2 with information |P|^2 / sigma^2).
  const double half_track = 0.5 * predictor.declaredTrackWidth();
  const std::vector<WindowResidual> residuals = computeResiduals(model, predictor, windows);
  const auto p = model.pointers();
  struct Sample {
    Eigen::Vector2d where;
    double r_dot_p, p_dot_p;
  };
  std::vector<Sample> samples;
  std::vector<double> components;
  for (size_t i = 0; i < windows.size(); ++i) {
    Eigen::Vector3d P = wheelUnits(predictor.slamIncrement(model.effects, p, windows[i].t0_s, windows[i].t1_s), half_track);
    Eigen::Vector3d r = wheelUnits(residuals[i].odometry, half_track);
    const bool constrained = windows[i].translation_constrained;
    if (!constrained) {  // only the turn is evidence
      P.head<2>().setZero();
      r.head<2>().setZero();
    }
    for (int c = constrained ? 0 : 2; c < 3; ++c) components.push_back(std::abs(r[c]));
    if (P.norm() < 0.1) continue;  // too little motion to say anything
    samples.push_back({windows[i].T_map_base0 * (0.5 * windows[i].reference.translation()), r.dot(P), P.squaredNorm()});
  }
  if (samples.size() < 20) return std::nullopt;
  const double sigma = std::max(1.4826 * median(components), 1e-4);  // robust residual scale per component
  struct Cell {
    double r_dot_p = 0.0, p_dot_p = 0.0;
    int n = 0;
    double z() const { return p_dot_p > 0 ? -r_dot_p / std::sqrt(p_dot_p) : 0.0; }  // slip estimate / its stddev * sigma
  };
  std::map<std::pair<long, long>, Cell> cells;
  const double size = cell_m;
  for (const Sample& s : samples) {
    Cell& c = cells[{std::lround(std::floor(s.where.x() / size)), std::lround(std::floor(s.where.y() / size))}];
    c.r_dot_p += s.r_dot_p;
    c.p_dot_p += s.p_dot_p;
    ++c.n;
  }
  auto z = [&](const Cell& c) { return c.z() / sigma; };
  auto seed = cells.end();
  for (auto it = cells.begin(); it != cells.end(); ++it) {
    if (it->second.n >= 2 && (seed == cells.end() || std::abs(z(it->second)) > std::abs(z(seed->second)))) seed = it;
  }
  if (seed == cells.end() || std::abs(z(seed->second)) < min_z) return std::nullopt;
  const double sign = z(seed->second) > 0 ? 1.0 : -1.0;
  std::set<std::pair<long, long>> region{seed->first};
  std::vector<std::pair<long, long>> frontier{seed->first};
  while (!frontier.empty()) {
    const auto c = frontier.back();
    frontier.pop_back();
    for (long dx = -1; dx <= 1; ++dx) {
      for (long dy = -1; dy <= 1; ++dy) {
        const std::pair<long, long> k{c.first + dx, c.second + dy};
        const auto it = cells.find(k);
        if (it == cells.end() || region.count(k)) continue;
        if (sign * z(it->second) < 0.5 * min_z) continue;
        region.insert(k);
        frontier.push_back(k);
      }
    }
  }
  Eigen::Vector4d box(1e18, 1e18, -1e18, -1e18);
  for (const auto& [ix, iy] : region) {
    box[0] = std::min(box[0], static_cast<double>(ix) * size);
    box[1] = std::min(box[1], static_cast<double>(iy) * size);
    box[2] = std::max(box[2], static_cast<double>(ix + 1) * size);
    box[3] = std::max(box[3], static_cast<double>(iy + 1) * size);
  }
  // The cells give the box to a cell; each edge then moves (in eighths of a cell, up to
  // a cell either way) to where the slip, fitted with the rest of the model held, explains
  // the windows best. The slip is nearly linear in the prediction: one Gauss-Newton step
  // from none, with each window's derivative by a small slip, is its least-squares value.
  const DeclaredModel declared;  // the slip effect reads nothing declared
  const std::array<double, kNumComponents> scale = residualScales(summarize(residuals));
  auto weighted = [&](const Window& w, const Eigen::Vector3d& v) {
    const double t = w.translation_constrained ? 1.0 / scale[kForward] : 0.0;
    return Eigen::Vector3d(v.x() * t, v.y() * t, v.z() / scale[kHeading]);
  };
  auto cost = [&](const Eigen::Vector4d& b) {
    if (b[2] - b[0] < 0.5 * size || b[3] - b[1] < 0.5 * size) return std::numeric_limits<double>::infinity();
    ModelState candidate = model;
    candidate.add(std::make_shared<RegionSlipEffect>(declared, b));
    const double h = 0.01;
    candidate.parameters.back()[0] = h;
    const auto q = candidate.pointers();
    double rd = 0.0, dd = 0.0, rr = 0.0;
    for (size_t i = 0; i < windows.size(); ++i) {
      const Window& w = windows[i];
      const Pose2 base = predictor.slamIncrement(model.effects, p, w.t0_s, w.t1_s);
      const Pose2 slipped = predictor.slamIncrement(candidate.effects, q, w.t0_s, w.t1_s);
      const Eigen::Vector3d r = weighted(w, residuals[i].odometry);
      const Eigen::Vector3d d = weighted(w, Eigen::Vector3d(slipped.x() - base.x(), slipped.y() - base.y(),
                                                            angleDiff(slipped.yaw(), base.yaw())) / h);
      rd += r.dot(d);
      dd += d.squaredNorm();
      rr += r.squaredNorm();
    }
    return dd > 0 ? rr - rd * rd / dd : rr;  // the weighted squares left at the best slip
  };
  double best = cost(box);
  for (int sweep = 0; sweep < 2; ++sweep) {
    bool moved = false;
    for (int edge = 0; edge < 4; ++edge) {
      const double start = box[edge];
      double best_value = start;
      for (int step = -8; step <= 8; ++step) {
        if (step == 0) continue;
        Eigen::Vector4d trial = box;
        trial[edge] = start + step * size / 8.0;
        const double c = cost(trial);
        if (c < best - 1e-9) {
          best = c;
          best_value = trial[edge];
        }
      }
      moved = moved || best_value != start;
      box[edge] = best_value;
    }
    if (!moved) break;
  }
  return box;
}

}  // namespace cairn::calib
