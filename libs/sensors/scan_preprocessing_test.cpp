#include "sensors/scan_preprocessing.h"

#include <cmath>
#include <limits>
#include <random>

#include "core/angles.h"
#include "testing/catch.h"

namespace cairn::sensors {
namespace {

struct Segment {
  Eigen::Vector2d a, b;
};

// Distance along the ray to the nearest segment, +inf when it hits none.
double raycast(const std::vector<Segment>& world, const Eigen::Vector2d& origin, double angle) {
  const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : world) {
    const Eigen::Vector2d e = s.b - s.a;
    const double denom = d.x() * (-e.y()) - d.y() * (-e.x());
    if (std::abs(denom) < 1e-12) continue;
    const Eigen::Vector2d w = s.a - origin;
    const double t = (w.x() * (-e.y()) - w.y() * (-e.x())) / denom;
    const double u = (d.x() * w.y() - d.y() * w.x()) / denom;
    if (t > 1e-9 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
  }
  return best;
}

double distanceToWorld(const std::vector<Segment>& world, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : world) {
    const Eigen::Vector2d e = s.b - s.a;
    const double u = std::clamp((p - s.a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (s.a + u * e - p).norm());
  }
  return best;
}

// A static scan from the laser pose T_world_laser, beams evenly from first to last angle.
LaserScan staticScan(const std::vector<Segment>& world, const Pose2& T_world_laser, double first_rad, double last_rad,
                     int beams, double range_max = 12.0) {
  LaserScan scan;
  scan.utime = 1'000'000;
  scan.range_min_m = 0.1f;
  scan.range_max_m = static_cast<float>(range_max);
  for (int i = 0; i < beams; ++i) {
    const double a = first_rad + (last_rad - first_rad) * i / (beams - 1);
    const double r = raycast(world, T_world_laser.translation(), T_world_laser.yaw() + a);
    scan.angles_rad.push_back(static_cast<float>(a));
    scan.ranges_m.push_back(r <= range_max ? static_cast<float>(r) : std::numeric_limits<float>::infinity());
    scan.time_offset_s.push_back(0.0f);
    scan.intensities.push_back(0.0f);
  }
  return scan;
}

int validCount(const LaserScan& scan) {
  int n = 0;
  for (float r : scan.ranges_m) n += std::isfinite(r) ? 1 : 0;
  return n;
}

std::vector<Segment> room() {  // 10 m x 10 m around the origin, off-centre
  const Eigen::Vector2d a(-4, -3), b(6, -3), c(6, 7), d(-4, 7);
  return {{a, b}, {b, c}, {c, d}, {d, a}};
}

}  // namespace

TEST_CASE("inf, NaN and out-of-range beams are removed, the others kept") {
  LaserScan scan;
  scan.range_min_m = 0.15f;
  scan.range_max_m = 12.0f;
  const float inf = std::numeric_limits<float>::infinity();
  scan.ranges_m = {1.0f, inf, std::nanf(""), -1.0f, 0.1f, 12.5f, 11.0f, 0.2f};
  scan.angles_rad.assign(scan.ranges_m.size(), 0.0f);
  scan.time_offset_s.assign(scan.ranges_m.size(), 0.0f);
  RangeFilterOptions options;
  options.min_range_m = 0.0;
  options.max_range_m = 100.0;
  CHECK(removeInvalidBeams(&scan, options) == 5);
  CHECK(scan.ranges_m[0] == 1.0f);
  CHECK(scan.ranges_m[6] == 11.0f);
  CHECK(scan.ranges_m[7] == 0.2f);
  CHECK(scan.ranges_m[1] == inf);  // no return stays no return
  CHECK(scan.ranges_m[5] == inf);
  CHECK(std::isnan(scan.ranges_m[2]));
  CHECK(std::isnan(scan.ranges_m[3]));
  CHECK(std::isnan(scan.ranges_m[4]));
  // The options narrow the sensor's limits further.
  options.min_range_m = 0.5;
  options.max_range_m = 10.0;
  CHECK(removeInvalidBeams(&scan, options) == 7);  // the five before and two more
  CHECK(validCount(scan) == 1);
}

TEST_CASE("beams grazing a known wall line are removed, the ones that meet it steeply are kept") {
  // A wall along y = 1; beams from 0 to 180 degrees every half degree.
  const std::vector<Segment> wall{{{-30.0, 1.0}, {30.0, 1.0}}};
  LaserScan scan = staticScan(wall, Pose2(), 0.0, kPi, 361);
  removeInvalidBeams(&scan, RangeFilterOptions{});
  const int before = validCount(scan);
  ParallelBeamFilterOptions options;
  options.min_incidence_deg = 10.0;
  const int removed = removeParallelBeams(&scan, options);
  CHECK(removed > 0);
  CHECK(validCount(scan) == before - removed);
  for (size_t i = 0; i < scan.size(); ++i) {
    const double deg = scan.angles_rad[i] * 180.0 / kPi;
    const double incidence = std::min(deg, 180.0 - deg);  // the angle between beam and wall
    if (incidence < 9.5) CHECK_FALSE(std::isfinite(scan.ranges_m[i]));
    if (incidence > 10.5 && i > 0 && i + 1 < scan.size()) CHECK(std::isfinite(scan.ranges_m[i]));
  }
  options.enabled = false;
  LaserScan again = staticScan(wall, Pose2(), 0.0, kPi, 361);
  CHECK(removeParallelBeams(&again, options) == 0);
}

TEST_CASE("the far beams just past a box edge are removed as occluded, the box's are kept") {
  // A box face at y = 1 for x >= 0 in front of a wall at y = 4: beams right of 90
  // degrees hit the box, beams left of it the wall.
  const std::vector<Segment> world{{{0.0, 1.0}, {30.0, 1.0}}, {{-30.0, 4.0}, {30.0, 4.0}}};
  // 30 to 150 degrees in 0.5 degree steps (beam 120 at 90 degrees): no grazing beams,
  // whose range steps would be depth jumps too.
  LaserScan scan = staticScan(world, Pose2(), kPi / 6, 5 * kPi / 6, 241);
  removeInvalidBeams(&scan, RangeFilterOptions{});
  const LaserScan original = scan;
  OcclusionFilterOptions options;
  options.depth_jump_m = 0.3;
  options.neighbours = 3;
  CHECK(removeOccludedBeams(&scan, options) == 3);
  int edge = -1;  // the last beam on the box
  for (int i = 0; i + 1 < static_cast<int>(original.size()); ++i) {
    if (std::isfinite(original.ranges_m[i]) && original.ranges_m[i + 1] - original.ranges_m[i] > 1.0f) edge = i;
  }
  REQUIRE(edge == 120);
  CHECK(std::isfinite(scan.ranges_m[edge]));
  for (int k = 1; k <= 3; ++k) CHECK_FALSE(std::isfinite(scan.ranges_m[edge + k]));
  CHECK(std::isfinite(scan.ranges_m[edge + 4]));
}

TEST_CASE("de-skewing recovers the static scan of a robot moving at constant velocity to under 1 mm") {
  const std::vector<Segment> world = room();
  const Eigen::Vector3d twist(1.0, 0.0, 0.8);  // 1 m/s forward while turning at 0.8 rad/s
  const Utime t0 = 1'000'000;
  const auto T_world_base = [&](Utime t) { return Pose2(0.5, 1.0, 0.3) * Pose2::exp(twist * utimeToSeconds(t - t0)); };
  const Pose2 T_base_laser(0.1, 0.05, 0.2);
  const int beams = 400;
  const double period = 0.1;

  LaserScan scan = staticScan(world, T_world_base(t0) * T_base_laser, -kPi, kPi * (1.0 - 2.0 / beams), beams);
  for (int i = 0; i < beams; ++i) {  // the beams as the moving sensor saw them
    const double offset = period * i / beams;
    scan.time_offset_s[i] = static_cast<float>(offset);
    const Pose2 T_world_laser = T_world_base(t0 + secondsToUtime(offset)) * T_base_laser;
    scan.ranges_m[i] = static_cast<float>(raycast(world, T_world_laser.translation(), T_world_laser.yaw() + scan.angles_rad[i]));
  }
  // Wheel odometry at 50 Hz in an odom frame that is not the world frame.
  const Pose2 T_odom_world(-3.0, 2.0, 1.0);
  PoseSource poses;
  for (Utime t = t0 - 100'000; t <= t0 + 200'000; t += 20'000) poses.add(t, T_odom_world * T_world_base(t));

  const auto worstError = [&](const LaserScan& s) {
    double worst = 0.0;
    const Pose2 T_world_laser0 = T_world_base(t0) * T_base_laser;
    for (size_t i = 0; i < s.size(); ++i) {
      const Eigen::Vector2d p(s.ranges_m[i] * std::cos(s.angles_rad[i]), s.ranges_m[i] * std::sin(s.angles_rad[i]));
      worst = std::max(worst, distanceToWorld(world, T_world_laser0 * p));
    }
    return worst;
  };
  CHECK(worstError(scan) > 0.05);  // the distortion is real

  LaserScan deskewed = scan;
  REQUIRE(deskewScan(&deskewed, poses, T_base_laser, DeskewOptions{}) == DeskewResult::kDone);
  CHECK(worstError(deskewed) < 1e-3);
  // Same beams as the static sensor at t0 would measure them in their new directions.
  const Pose2 T_world_laser0 = T_world_base(t0) * T_base_laser;
  double worst_range = 0.0;
  for (size_t i = 0; i < deskewed.size(); ++i) {
    CHECK(deskewed.time_offset_s[i] == 0.0f);
    const double expected = raycast(world, T_world_laser0.translation(), T_world_laser0.yaw() + deskewed.angles_rad[i]);
    worst_range = std::max(worst_range, std::abs(expected - deskewed.ranges_m[i]));
  }
  CHECK(worst_range < 1e-3);

  SECTION("without poses covering the sweep the scan is left alone") {
    PoseSource late;
    late.add(t0 + 50'000, Pose2());
    late.add(t0 + 70'000, Pose2());
    LaserScan untouched = scan;
    CHECK(deskewScan(&untouched, late, T_base_laser, DeskewOptions{}) == DeskewResult::kNoPose);
    CHECK(untouched.ranges_m == scan.ranges_m);
  }
}

TEST_CASE("pose source interpolates, extrapolates a little, and rejects stamps out of order") {
  PoseSource poses;
  poses.add(0, Pose2(0, 0, 0));
  poses.add(1'000'000, Pose2(1, 0, 0));
  poses.add(500'000, Pose2(9, 9, 0));  // out of order
  CHECK(poses.rejected() == 1);
  Pose2 p;
  REQUIRE(poses.poseAt(250'000, 0.0, &p));
  CHECK(p.x() == Approx(0.25));
  REQUIRE(poses.poseAt(1'100'000, 0.2, &p));
  CHECK(p.x() == Approx(1.1));
  CHECK_FALSE(poses.poseAt(1'300'000, 0.2, &p));
  CHECK_FALSE(poses.poseAt(-1, 0.2, &p));
}

TEST_CASE("curvature is zero on a wall and high at a room's corners, which become corner features") {
  const std::vector<Segment> world = room();
  const int beams = 720;
  LaserScan scan = staticScan(world, Pose2(), -kPi, kPi * (1.0 - 2.0 / beams), beams);
  removeInvalidBeams(&scan, RangeFilterOptions{});
  const std::vector<float> curvature = computeCurvature(scan, CurvatureOptions{});
  const ScanFeatures features = extractFeatures(scan, curvature, Pose2(0.1, 0.0, 0.0), FeatureOptions{});
  // Each corner of the room (in the base frame: laser points + 0.1 m in x) is found once.
  const std::vector<Eigen::Vector2d> corners{{-3.9, -3}, {6.1, -3}, {6.1, 7}, {-3.9, 7}};
  REQUIRE(features.corners.size() == corners.size());
  for (const Eigen::Vector2d& c : corners) {
    double nearest = 1e9;
    for (const FeaturePoint& f : features.corners) nearest = std::min(nearest, (f.p_base - c).norm());
    CHECK(nearest < 0.1);
  }
  for (const FeaturePoint& f : features.corners) CHECK(f.curvature > 0.5f);
  CHECK(features.flats.size() > 500);
  for (const FeaturePoint& f : features.flats) CHECK(f.curvature < 0.05f);
}

TEST_CASE("no sector holds more than max_corners_per_sector corners") {
  // A serrated wall: teeth every 0.4 m give far more corners than the limit.
  std::vector<Segment> world;
  for (int k = -25; k < 25; ++k) {
    const double x = 0.4 * k;
    world.push_back({{x, 3.0}, {x + 0.2, 3.3}});
    world.push_back({{x + 0.2, 3.3}, {x + 0.4, 3.0}});
  }
  LaserScan scan = staticScan(world, Pose2(), 0.3, kPi - 0.3, 900);
  removeInvalidBeams(&scan, RangeFilterOptions{});
  const std::vector<float> curvature = computeCurvature(scan, CurvatureOptions{});
  FeatureOptions options;
  options.sectors = 6;
  options.max_corners_per_sector = 1000;
  const size_t unlimited = extractFeatures(scan, curvature, Pose2(), options).corners.size();
  options.max_corners_per_sector = 3;
  const ScanFeatures limited = extractFeatures(scan, curvature, Pose2(), options);
  CHECK(unlimited > 6 * 3);
  CHECK(limited.corners.size() == 6 * 3);
  // Count per sector, with the sectors cut as extractFeatures cuts them.
  std::vector<int> valid;
  for (size_t i = 0; i < curvature.size(); ++i)
    if (std::isfinite(curvature[i])) valid.push_back(static_cast<int>(i));
  std::vector<int> per_sector(6, 0);
  for (const FeaturePoint& f : limited.corners) {
    const size_t rank = std::lower_bound(valid.begin(), valid.end(), f.beam) - valid.begin();
    for (int s = 0; s < 6; ++s)
      if (rank >= valid.size() * s / 6 && rank < valid.size() * (s + 1) / 6) ++per_sector[s];
  }
  for (int s = 0; s < 6; ++s) CHECK(per_sector[s] == 3);
}

TEST_CASE("the voxel filter averages the points of each cell, independently of their order") {
  std::vector<FeaturePoint> points{{{0.01, 0.01}, 0.1f, 0}, {{0.03, 0.05}, 0.3f, 1}, {{0.51, 0.0}, 0.0f, 2}};
  VoxelFilterOptions options;
  CHECK(voxelFilter(points, options).size() == 3);  // disabled by default
  options.enabled = true;
  options.leaf_size_m = 0.1;
  const std::vector<FeaturePoint> a = voxelFilter(points, options);
  REQUIRE(a.size() == 2);
  CHECK(a[0].p_base.x() == Approx(0.02));
  CHECK(a[0].p_base.y() == Approx(0.03));
  CHECK(a[0].curvature == Approx(0.2f));
  std::reverse(points.begin(), points.end());
  const std::vector<FeaturePoint> b = voxelFilter(points, options);
  REQUIRE(b.size() == 2);
  CHECK(b[1].p_base.x() == a[1].p_base.x());
}

}  // namespace cairn::sensors

namespace cairn::sensors {

TEST_CASE("a spray of spurious short returns in a sector is removed, the room's walls and a three-beam post kept") {
  // The room, 720 beams over the full turn (0.5 deg), and a post of 0.08 m at 3 m: three beams.
  std::vector<Segment> world = room();
  world.push_back({{3.0, -0.04}, {3.0, 0.04}});
  const LaserScan clean = staticScan(world, Pose2(0, 0, 0), -M_PI, M_PI - 2 * M_PI / 720, 720);
  LaserScan scan = clean;
  // Sunlight over 40 beams (20 deg) pointing at +90 deg: every other beam a random short range.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<int> noisy;
  for (int i = 520; i < 560; i += 2) {
    scan.ranges_m[static_cast<size_t>(i)] = static_cast<float>(0.15 + uniform(rng) * (clean.ranges_m[static_cast<size_t>(i)] - 0.15));
    noisy.push_back(i);
  }
  IsolatedBeamFilterOptions options;
  options.enabled = true;
  const int removed = removeIsolatedBeams(&scan, options);
  int noise_left = 0;
  for (int i : noisy) noise_left += std::isfinite(scan.ranges_m[static_cast<size_t>(i)]) ? 1 : 0;
  int wall_lost = 0;
  for (size_t i = 0; i < scan.size(); ++i) {
    if (std::find(noisy.begin(), noisy.end(), static_cast<int>(i)) == noisy.end() && !std::isfinite(scan.ranges_m[i])) ++wall_lost;
  }
  INFO("removed " << removed << ", noise left " << noise_left << " of " << noisy.size() << ", wall beams lost " << wall_lost);
  CHECK(noise_left <= 2);
  CHECK(wall_lost == 0);
  // The post's three beams (around angle 0, at 3 m) are still there.
  int post = 0;
  for (size_t i = 0; i < scan.size(); ++i) post += std::abs(scan.ranges_m[i] - 3.0f) < 0.01f ? 1 : 0;
  CHECK(post >= 3);
  LaserScan off = clean;
  CHECK(removeIsolatedBeams(&off, IsolatedBeamFilterOptions{}) == 0);  // off by default
}

}  // namespace cairn::sensors
