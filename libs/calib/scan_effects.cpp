#include "calib/scan_effects.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace cairn::calib {
namespace {

// Per block of scan time: the cost at a value, on the beams that had a line at the identity.
struct BlockCosts {
  std::map<long, double> fit, heldout;
};

BlockCosts blockCosts(const std::vector<ScanResidualFigures>& figures, const std::vector<ScanResidualFigures>& at_identity,
                      double block_s, double cap2) {
  BlockCosts out;
  for (int part = 0; part < 2; ++part) {
    auto& blocks = part == 0 ? out.fit : out.heldout;
    const auto& now = figures[static_cast<size_t>(part)].per_scan;
    const auto& ref = at_identity[static_cast<size_t>(part)].per_scan;
    for (size_t i = 0; i < now.size() && i < ref.size(); ++i) {
      const int lost = std::max(0, ref[i].with_neighbours - now[i].with_neighbours);
      blocks[std::lround(std::floor(now[i].t_s / block_s))] += now[i].truncated_sum_m2 + lost * cap2;
    }
  }
  return out;
}

double total(const std::map<long, double>& blocks) {
  double sum = 0.0;
  for (const auto& [k, v] : blocks) sum += v;
  return sum;
}

std::vector<double> values(const std::map<long, double>& blocks) {
  std::vector<double> out;
  for (const auto& [k, v] : blocks) out.push_back(v);
  return out;
}

}  // namespace

ScalarScanFit fitScanScalar(const std::function<std::vector<ScanResidualFigures>(double)>& evaluate, double lo,
                            double hi, double identity, double block_s, double cap_m) {
  ScalarScanFit fit;
  const double cap2 = cap_m * cap_m;
  const std::vector<ScanResidualFigures> at_identity = evaluate(identity);
  if (at_identity.size() != 2 || at_identity[0].with_neighbours < 100 || at_identity[1].with_neighbours < 100) {
    return fit;
  }
  auto costs = [&](double v) { return blockCosts(evaluate(v), at_identity, block_s, cap2); };
  auto train = [&](double v) { return total(costs(v).fit); };
  // A coarse grid first (the cost need not have one minimum over the whole range), then a
  // golden-section search within a grid step either side of the best point.
  constexpr int kGrid = 8;
  double best_v = identity, best_cost = train(identity);
  for (int i = 0; i <= kGrid; ++i) {
    const double v = lo + (hi - lo) * i / kGrid;
    const double cost = train(v);
    if (cost < best_cost) {
      best_cost = cost;
      best_v = v;
    }
  }
  const double step = (hi - lo) / kGrid;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = std::max(lo, best_v - step), b = std::min(hi, best_v + step);
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = train(c), fd = train(d);
  for (int i = 0; i < 10; ++i) {  // the bracket shrinks to 0.008 of its width
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - g * (b - a);
      fc = train(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + g * (b - a);
      fd = train(d);
    }
  }
  fit.value = 0.5 * (a + b);
  const BlockCosts base = blockCosts(at_identity, at_identity, block_s, cap2);
  const std::vector<ScanResidualFigures> at_fit = evaluate(fit.value);
  const BlockCosts best = blockCosts(at_fit, at_identity, block_s, cap2);
  const PairedComparison on_fit = comparePaired(values(best.fit), values(base.fit));
  fit.fit_z = on_fit.t;
  fit.fit_blocks = on_fit.windows;
  fit.heldout = comparePaired(values(best.heldout), values(base.heldout));
  fit.heldout_before = at_identity[1];
  fit.heldout_after = at_fit[1];
  // Sandwich: var = sum of the blocks' squared gradients / (sum of their curvatures)^2.
  const double h = std::max(1e-4, 0.01 * (hi - lo));
  const BlockCosts plus = costs(fit.value + h), minus = costs(fit.value - h);
  double gradients2 = 0.0, curvature = 0.0;
  for (const auto& [k, v] : best.fit) {
    const double p = plus.fit.count(k) ? plus.fit.at(k) : v, m = minus.fit.count(k) ? minus.fit.at(k) : v;
    const double gradient = (p - m) / (2.0 * h);
    gradients2 += gradient * gradient;
    curvature += (p + m - 2.0 * v) / (h * h);
  }
  if (curvature > 0) fit.stddev = std::sqrt(gradients2) / curvature;
  fit.valid = true;
  return fit;
}

std::vector<Eigen::Vector3d> scanTwists(const ModelState& model, const Predictor& predictor,
                                        const std::vector<LaserScan>& scans, Utime epoch, double scan_time_shift_s,
                                        double period_s) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(scans.size());
  const auto p = model.pointers();
  const double h = 0.5 * std::max(period_s, 1e-3);
  for (const LaserScan& scan : scans) {
    const double t = utimeToSeconds(scan.utime - epoch) + scan_time_shift_s;
    if (!predictor.wheels().covers(t - h, t + h)) {
      out.push_back(Eigen::Vector3d::Zero());
      continue;
    }
    out.push_back(predictor.slamIncrement(model.effects, p, t - h, t + h).log() / (2.0 * h));
  }
  return out;
}

double scanPeriod(const std::vector<LaserScan>& scans) {
  std::vector<double> dt;
  for (size_t i = 1; i < scans.size(); ++i) dt.push_back(utimeToSeconds(scans[i].utime - scans[i - 1].utime));
  if (dt.empty()) return 0.0;
  std::nth_element(dt.begin(), dt.begin() + static_cast<long>(dt.size() / 2), dt.end());
  return dt[dt.size() / 2];
}

}  // namespace cairn::calib
