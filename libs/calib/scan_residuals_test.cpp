#include "calib/scan_residuals.h"

#include <cmath>
#include <limits>
#include <random>

#include "core/angles.h"
#include "testing/catch.h"

namespace cairn::calib {
namespace {

// A 10 m x 6 m room; the laser (at the base, 0.1 m ahead) drives a circle twice.
constexpr double kWalls[4] = {0.0, 10.0, 0.0, 6.0};  // x_min, x_max, y_min, y_max

double castRay(const Eigen::Vector2d& o, double angle) {
  const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
  double best = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 2; ++axis) {
    for (int side = 0; side < 2; ++side) {
      const double wall = kWalls[2 * axis + side];
      if (std::abs(d[axis]) < 1e-12) continue;
      const double t = (wall - o[axis]) / d[axis];
      if (t > 0) best = std::min(best, t);
    }
  }
  return best;
}

struct Drive {
  std::vector<LaserScan> scans;
  std::vector<TimedPose> reference;
};

Drive drive(const Pose2& T_base_laser, double noise_m = 0.0) {
  Drive out;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int i = 0; i < 300; ++i) {
    const double t = 0.1 * i;
    const double phase = 2.0 * kPi * t / 15.0;
    const Pose2 base(5.0 + 2.0 * std::cos(phase), 3.0 + 2.0 * std::sin(phase), phase + 0.5 * kPi);
    const Pose2 laser = base * T_base_laser;
    LaserScan scan;
    scan.utime = secondsToUtime(t);
    scan.range_min_m = 0.1f;
    scan.range_max_m = 20.0f;
    for (int b = 0; b < 180; ++b) {  // 2 degree steps
      const double a = degToRad(2.0 * b - 180.0);
      scan.angles_rad.push_back(static_cast<float>(a));
      scan.ranges_m.push_back(static_cast<float>(castRay(laser.translation(), laser.yaw() + a) + noise_m * noise(rng)));
    }
    out.scans.push_back(scan);
    out.reference.push_back({t, base});
  }
  return out;
}

}  // namespace

TEST_CASE("scans at their true poses agree with the map of the other scans") {
  const Pose2 mount(0.1, 0.0, 0.0);
  const Drive d = drive(mount);
  const ScanResidualFigures f = scanToMapResiduals(d.scans, d.reference, 0, 0.0, mount, {}, 15.0, 30.0, {});
  CHECK(f.scans == 75);
  CHECK(f.beams > 5000);
  CHECK(f.matchedFraction() > 0.9);
  CHECK(f.rms_m < 0.006);  // voxel thinning and the line fit, no noise
}

TEST_CASE("a heading error in part of the reference shows in the scan-to-map residuals") {
  const Pose2 mount(0.1, 0.0, 0.0);
  Drive d = drive(mount);
  for (auto& p : d.reference) {
    if (p.t_s >= 15.0) p.pose = p.pose * Pose2(0.0, 0.0, degToRad(1.5));
  }
  const ScanResidualFigures f = scanToMapResiduals(d.scans, d.reference, 0, 0.0, mount, {}, 15.0, 30.0, {});
  CHECK(f.rms_m > 0.02);
}

TEST_CASE("a range bias the model removes leaves the residuals as small as without it") {
  const Pose2 mount(0.1, 0.0, 0.0);
  Drive d = drive(mount);
  for (auto& scan : d.scans) {
    for (auto& r : scan.ranges_m) r += 0.08f;
  }
  const ScanResidualFigures biased = scanToMapResiduals(d.scans, d.reference, 0, 0.0, mount, {}, 15.0, 30.0, {});
  const ScanResidualFigures corrected =
      scanToMapResiduals(d.scans, d.reference, 0, 0.0, mount, {1.0, -0.08}, 15.0, 30.0, {});
  CHECK(corrected.rms_m < 0.006);
  CHECK(biased.rms_m > 2.0 * corrected.rms_m);
}

TEST_CASE("scans without a reference pose are not scored") {
  const Pose2 mount(0.1, 0.0, 0.0);
  Drive d = drive(mount);
  d.reference.resize(100);  // SLAM placed only the first 10 s
  const ScanResidualFigures f = scanToMapResiduals(d.scans, d.reference, 0, 0.0, mount, {}, 15.0, 30.0, {});
  CHECK(f.scans == 0);
  CHECK(f.matched == 0);
}

}  // namespace cairn::calib

namespace cairn::calib {

TEST_CASE("the range bias is found from how revisits of the walls disagree") {
  const Pose2 mount(0.1, 0.0, 0.0);
  Drive d = drive(mount, 0.01);
  for (auto& scan : d.scans) {
    for (auto& r : scan.ranges_m) r += 0.05f;
  }
  const RangeBiasFit fit = fitRangeBias(d.scans, d.reference, 0, 0.0, mount, 15.0, {});
  REQUIRE(fit.valid);
  CHECK(fit.bias_m == Approx(0.05).margin(0.005));
  CHECK(fit.heldout_improvement > 0.2);
  CHECK(fit.delta_bic < -10.0);
  CHECK(fit.heldout_after.rms_m < fit.heldout_before.rms_m);
}

TEST_CASE("without a range bias the fitted bias stays near zero and explains nothing") {
  const Pose2 mount(0.1, 0.0, 0.0);
  const Drive d = drive(mount, 0.01);
  const RangeBiasFit fit = fitRangeBias(d.scans, d.reference, 0, 0.0, mount, 15.0, {});
  REQUIRE(fit.valid);
  CHECK(std::abs(fit.bias_m) < 0.003);
  CHECK(fit.heldout_improvement < 0.05);
}

}  // namespace cairn::calib
