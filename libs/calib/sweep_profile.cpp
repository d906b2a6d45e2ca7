#include "calib/sweep_profile.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

namespace cairn::calib {
namespace {

std::map<long long, ScanCost> byTime(const ScanResidualFigures& figures, Utime epoch) {
  std::map<long long, ScanCost> out;
  const double epoch_ms = 1e3 * utimeToSeconds(epoch);
  for (const ScanCost& c : figures.per_scan) out[std::llround(epoch_ms + 1e3 * c.t_s)] = c;
  return out;
}

double total(const std::map<long, double>& blocks) {
  double sum = 0.0;
  for (const auto& [k, v] : blocks) sum += v;
  return sum;
}

// The two block maps' values on their common blocks.
void common(const std::map<long, double>& a, const std::map<long, double>& b, std::vector<double>* va,
            std::vector<double>* vb) {
  for (const auto& [k, v] : a) {
    const auto it = b.find(k);
    if (it == b.end()) continue;
    va->push_back(v);
    vb->push_back(it->second);
  }
}

// y = a x^2 + b x + c through three points: {a, b}.
std::array<double, 2> parabola(const std::array<double, 3>& x, const std::array<double, 3>& y) {
  const double d01 = (y[1] - y[0]) / (x[1] - x[0]), d12 = (y[2] - y[1]) / (x[2] - x[1]);
  const double a = (d12 - d01) / (x[2] - x[0]);
  return {a, d01 - a * (x[0] + x[1])};
}

// Block costs are compared as ratios (their logs): a block's cost scales with how much
// structure it sees and how far SLAM strays there, so a sum is ruled by a few blocks (SLAM
// runs that stray differently) while the ratios of most blocks carry the sweep.
constexpr double kFloorM2 = 1e-6;
// Baselines: SLAM at no sweep and at +- this fraction of a period (a sweep far below what the
// campaign's clean logs can tell, 5 ms of a 100 ms period). SLAM's outcome depends on its
// input chaotically (on a clean tuning log the run at no sweep was 80 % worse than one at
// 46 ms): a sweep must beat every baseline, not one run that happened to stray.
constexpr double kBaselineFraction = 0.05;

}  // namespace

PairedRatios pairedRatios(const std::vector<double>& log_ratios) {
  PairedRatios out;
  out.blocks = static_cast<int>(log_ratios.size());
  if (log_ratios.empty()) return out;
  const double n = static_cast<double>(log_ratios.size());
  double sum = 0.0, sum2 = 0.0;
  for (double r : log_ratios) {
    sum += r;
    sum2 += r * r;
  }
  const double mean = sum / n;
  out.improvement = 1.0 - std::exp(-mean);
  if (n < 2) return out;
  const double variance = std::max(sum2 / n - mean * mean, 0.0) * n / (n - 1.0);
  out.t = variance > 0 ? mean / std::sqrt(variance / n) : 0.0;
  return out;
}

SweepTrial sweepTrial(double sweep_s, const std::vector<ScanResidualFigures>& figures, Utime epoch) {
  SweepTrial t;
  t.sweep_s = sweep_s;
  if (figures.size() == 2) {
    t.fit = byTime(figures[0], epoch);
    t.heldout = byTime(figures[1], epoch);
  }
  return t;
}

SweepProfile::SweepProfile(double period_s, double block_s, double cap_m)
    : period_s_(period_s), block_s_(block_s), cap2_(cap_m * cap_m) {}

const SweepTrial* SweepProfile::at(double sweep_s) const {
  for (const SweepTrial& t : trials_) {
    if (std::abs(t.sweep_s - sweep_s) < 1e-9) return &t;
  }
  return nullptr;
}

std::map<long, double> SweepProfile::blocks(const SweepTrial& trial, bool heldout) const {
  std::map<long, double> out;
  const SweepTrial* zero = at(0.0);
  if (zero == nullptr) return out;
  const auto& now = heldout ? trial.heldout : trial.fit;
  const auto& ref = heldout ? zero->heldout : zero->fit;
  for (const auto& [ms, c] : now) {
    const auto it = ref.find(ms);
    if (it == ref.end()) continue;  // a scan SLAM placed in one run only
    const int lost = std::max(0, it->second.with_neighbours - c.with_neighbours);
    out[std::lround(std::floor(1e-3 * static_cast<double>(ms) / block_s_))] += c.truncated_sum_m2 + lost * cap2_;
  }
  return out;
}

std::vector<double> SweepProfile::logRatios(const SweepTrial& trial, bool heldout, const SweepTrial& baseline) const {
  std::vector<double> with, without, out;
  common(blocks(trial, heldout), blocks(baseline, heldout), &with, &without);
  for (size_t i = 0; i < with.size(); ++i) {
    if (with[i] <= 0.0 && without[i] <= 0.0) continue;  // a block without a matched beam in either run
    out.push_back(std::log((without[i] + kFloorM2) / (with[i] + kFloorM2)));
  }
  return out;
}

void SweepProfile::add(SweepTrial trial) {
  trials_.push_back(std::move(trial));
  for (SweepTrial& t : trials_) {  // against the run at no sweep, once it is there
    t.fit_cost = total(blocks(t, false));
    t.heldout_cost = total(blocks(t, true));
    const SweepTrial* zero = at(0.0);
    const std::vector<double> r = zero ? logRatios(t, false, *zero) : std::vector<double>();
    t.fit_score = r.empty() ? 0.0 : std::accumulate(r.begin(), r.end(), 0.0) / static_cast<double>(r.size());
  }
}

double SweepProfile::vertex() const {
  std::vector<const SweepTrial*> sorted;
  for (const SweepTrial& t : trials_) sorted.push_back(&t);
  std::sort(sorted.begin(), sorted.end(), [](const auto* a, const auto* b) { return a->sweep_s < b->sweep_s; });
  size_t best = 0;
  for (size_t i = 1; i < sorted.size(); ++i) {
    if (sorted[i]->fit_score > sorted[best]->fit_score) best = i;
  }
  if (sorted.size() < 3) return sorted[best]->sweep_s;
  const size_t mid = std::clamp<size_t>(best, 1, sorted.size() - 2);
  const std::array<double, 3> x{sorted[mid - 1]->sweep_s, sorted[mid]->sweep_s, sorted[mid + 1]->sweep_s};
  const std::array<double, 3> y{-sorted[mid - 1]->fit_score, -sorted[mid]->fit_score, -sorted[mid + 1]->fit_score};
  const auto [a, b] = parabola(x, y);
  if (!(a > 0)) return sorted[best]->sweep_s;
  return std::clamp(-b / (2.0 * a), x[0], x[2]);
}

std::optional<double> SweepProfile::next() const {
  const double half = 0.5 * period_s_, small = kBaselineFraction * period_s_;
  switch (trials_.size()) {
    case 0: return 0.0;
    case 1: return small;
    case 2: return -small;
    case 3: return half;
    case 4: return -half;
    case 5:
    case 6: {
      const double side = at(half)->fit_score >= at(-half)->fit_score ? 1.0 : -1.0;
      return side * (trials_.size() == 5 ? 0.5 * half : period_s_);
    }
    case 7:
    case 8: {
      // The parabola's vertex; when that is the search bound itself (the cost still falls
      // there), the value between it and the trial before.
      const double v = vertex();
      const auto tried = [&](double x) {
        for (const SweepTrial& t : trials_) {
          if (std::abs(t.sweep_s - x) < 0.02 * period_s_) return true;
        }
        return false;
      };
      if (!tried(v)) return v;
      if (std::abs(std::abs(v) - period_s_) < 1e-9 && !tried(0.75 * v)) return 0.75 * v;
      return std::nullopt;
    }
    default: return std::nullopt;
  }
}

ProfiledSweep SweepProfile::result() const {
  ProfiledSweep out;
  const SweepTrial* zero = at(0.0);
  if (zero == nullptr || trials_.size() < 2) return out;
  const SweepTrial* best = zero;
  for (const SweepTrial& t : trials_) {
    if (t.fit_score > best->fit_score) best = &t;
  }
  out.valid = true;
  out.value = best->sweep_s;
  // Judged against each baseline run (no sweep, and +-kBaselineFraction of a period): the
  // weakest comparison counts, on the fitting part and on the held-out part.
  bool first = true;
  for (const SweepTrial& b : trials_) {
    if (std::abs(b.sweep_s) > 1.01 * kBaselineFraction * period_s_) continue;
    const PairedRatios fit = pairedRatios(logRatios(*best, false, b));
    const PairedRatios heldout = pairedRatios(logRatios(*best, true, b));
    if (first || fit.t < out.fit_z) {
      out.fit_z = fit.t;
      out.fit_blocks = fit.blocks;
    }
    if (first || heldout.t < out.heldout.t) out.heldout = heldout;
    first = false;
  }
  // Sandwich on the fitting blocks' parabolas (of the log cost) through the best trial and
  // its neighbours.
  std::vector<const SweepTrial*> sorted;
  for (const SweepTrial& t : trials_) sorted.push_back(&t);
  std::sort(sorted.begin(), sorted.end(), [](const auto* a, const auto* b) { return a->sweep_s < b->sweep_s; });
  out.stddev = std::numeric_limits<double>::quiet_NaN();
  if (sorted.size() < 3) return out;
  const size_t i = static_cast<size_t>(std::find(sorted.begin(), sorted.end(), best) - sorted.begin());
  const size_t mid = std::clamp<size_t>(i, 1, sorted.size() - 2);
  const std::array<const SweepTrial*, 3> three{sorted[mid - 1], sorted[mid], sorted[mid + 1]};
  const std::array<double, 3> x{three[0]->sweep_s, three[1]->sweep_s, three[2]->sweep_s};
  const std::array<std::map<long, double>, 3> b{blocks(*three[0], false), blocks(*three[1], false),
                                                blocks(*three[2], false)};
  double gradients2 = 0.0, curvature = 0.0;
  for (const auto& [k, v] : b[1]) {
    if (!b[0].count(k) || !b[2].count(k)) continue;
    const auto [a2, a1] = parabola(x, {std::log(b[0].at(k) + kFloorM2), std::log(v + kFloorM2),
                                       std::log(b[2].at(k) + kFloorM2)});
    const double g = 2.0 * a2 * out.value + a1;
    gradients2 += g * g;
    curvature += 2.0 * a2;
  }
  if (curvature > 0) out.stddev = std::sqrt(gradients2) / curvature;
  // The profile is known at its trials only, each with SLAM's scatter of its own run (on
  // the campaign's tuning logs a trial between two good ones can fail to converge): the
  // value is not told finer than half the distance to the nearest other trial.
  double spacing = std::numeric_limits<double>::infinity();
  for (const SweepTrial& t : trials_) {
    if (&t != best) spacing = std::min(spacing, std::abs(t.sweep_s - best->sweep_s));
  }
  if (std::isfinite(out.stddev)) out.stddev = std::max(out.stddev, 0.5 * spacing);
  return out;
}

}  // namespace cairn::calib
