#include "calib/sweep_profile.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "testing/catch.h"

using namespace cairn;
using namespace cairn::calib;

namespace {

// A run's scans at 10 Hz over 100 s (fitting part the first half): each scan's cost is
// `curve(sweep)` plus per-scan noise that every run shares (the scene) and noise of its own
// (SLAM's run-to-run scatter).
SweepTrial trial(double sweep_s, double (*curve)(double), double own_noise, unsigned seed, Utime epoch) {
  std::mt19937 scene(7), own(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<ScanResidualFigures> figures(2);
  for (int i = 0; i < 1000; ++i) {
    const double t = 0.1 * i;
    ScanCost c;
    c.t_s = t - utimeToSeconds(epoch);
    c.with_neighbours = 100;
    c.truncated_sum_m2 = std::max(0.0, 0.01 * (1.0 + 0.3 * n(scene)) + curve(sweep_s) * (1.0 + 0.2 * n(scene)) +
                                           own_noise * n(own));
    figures[t < 50.0 ? 0 : 1].per_scan.push_back(c);
  }
  return sweepTrial(sweep_s, figures, epoch);
}

double bowl(double s) { return 0.02 * std::pow((s - 0.035) / 0.1, 2); }
double flat(double) { return 0.0; }
double beyond(double s) { return 0.02 * std::pow((s - 0.2) / 0.1, 2); }

ProfiledSweep run(double (*curve)(double), double own_noise, std::vector<double>* tried) {
  SweepProfile profile(0.1, 2.0, 0.3);
  unsigned seed = 1;
  while (const auto s = profile.next()) {
    tried->push_back(*s);
    // Every run has an epoch of its own (its first SLAM pose): the scans line up by time.
    profile.add(trial(*s, curve, own_noise, seed, static_cast<Utime>(seed) * 100000));
    ++seed;
  }
  return profile.result();
}

}  // namespace

TEST_CASE("the sweep profile finds the sweep that SLAM on de-swept scans likes best") {
  std::vector<double> tried;
  const ProfiledSweep fit = run(bowl, 1e-4, &tried);
  REQUIRE(fit.valid);
  // 0 and +-P/20, +-P/2, then P/4 and P on the better side, then the parabola's vertex.
  REQUIRE(tried.size() >= 8);
  CHECK(tried[0] == 0.0);
  CHECK(tried[1] == Approx(0.005));
  CHECK(tried[2] == Approx(-0.005));
  CHECK(tried[3] == Approx(0.05));
  CHECK(tried[4] == Approx(-0.05));
  CHECK(tried[5] == Approx(0.025));
  CHECK(tried[6] == Approx(0.1));
  CHECK(fit.value == Approx(0.035).margin(0.008));
  CHECK(tried.size() <= 9);
  CHECK(fit.fit_z > 10.0);
  CHECK(fit.heldout.t > 10.0);  // the held-out blocks too
  CHECK(fit.heldout.improvement > 0.05);
  REQUIRE(std::isfinite(fit.stddev));
  CHECK(fit.stddev < 0.01);
  CHECK(fit.stddev >= 0.5 * std::abs(fit.value - 0.025));  // no finer than the trials around it
}

TEST_CASE("a sweep profile without a sweep in the data finds no significant one") {
  std::vector<double> tried;
  const ProfiledSweep fit = run(flat, 1e-4, &tried);
  REQUIRE(fit.valid);
  CHECK(tried.size() >= 7);
  CHECK(std::abs(fit.fit_z) < 4.0);
}

TEST_CASE("a cost still falling at the search bound is also tried between the bound and the trial before") {
  std::vector<double> tried;
  const ProfiledSweep fit = run(beyond, 1e-4, &tried);
  REQUIRE(fit.valid);
  CHECK(std::find_if(tried.begin(), tried.end(), [](double s) { return std::abs(s - 0.075) < 1e-9; }) != tried.end());
  CHECK(fit.value == Approx(0.1));
  CHECK(fit.fit_z > 10.0);
}

// The run at no sweep strays (its cost 1.8 times the others', as SLAM did on a clean tuning
// log): a trial sweep beats it, but not the baselines beside it.
double lucky_zero_curve(double) { return 0.0; }
TEST_CASE("a sweep that beats only the run at no sweep, not the baselines beside it, is not significant") {
  SweepProfile profile(0.1, 2.0, 0.3);
  unsigned seed = 1;
  while (const auto s = profile.next()) {
    SweepTrial t = trial(*s, lucky_zero_curve, 1e-4, seed, static_cast<Utime>(seed) * 100000);
    ++seed;
    if (*s == 0.0) {
      for (auto* part : {&t.fit, &t.heldout}) {
        for (auto& [ms, c] : *part) c.truncated_sum_m2 *= 1.8;
      }
    }
    profile.add(t);
  }
  const ProfiledSweep fit = profile.result();
  REQUIRE(fit.valid);
  CHECK(fit.fit_z < 4.0);
}
