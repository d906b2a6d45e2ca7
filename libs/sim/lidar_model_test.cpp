#include "sim/lidar_model.h"

#include <cmath>

#include "core/angles.h"
#include "sensors/scan_preprocessing.h"
#include "testing/catch.h"

namespace cairn::sim {
namespace {

// A round room approximated by many short walls, radius 5 m around the origin.
SegmentWorld roundRoom() {
  std::vector<Segment> walls;
  const int n = 720;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n, b = 2 * kPi * (i + 1) / n;
    walls.push_back({{5 * std::cos(a), 5 * std::sin(a)}, {5 * std::cos(b), 5 * std::sin(b)}});
  }
  return SegmentWorld(walls, 0.5);
}

// A single long wall along y = 3.
SegmentWorld wall() { return SegmentWorld({{{-50, 3}, {50, 3}}}); }

LaserScan sweep(LidarModel& lidar, const World& world, const Pose2& T_world_base) {
  lidar.startSweep(0);
  for (int i = 0; i < lidar.spec().num_beams; ++i) lidar.castBeam(i, world, T_world_base);
  return lidar.finishSweep();
}

LidarOptions noiseless(const std::string& model) {
  LidarOptions o;
  o.model = model;
  o.range_noise_m = 0.0;
  return o;
}

}  // namespace

TEST_CASE("lidar presets follow their data sheets") {
  CHECK(noiseless("rplidar_a2").spec().num_beams == 400);
  CHECK(noiseless("hokuyo_urg").spec().num_beams == 682);
  CHECK(noiseless("hokuyo_urg").spec().range_max_m == 4.0);
  const LidarSpec sick = noiseless("sick_lms").spec();
  CHECK(sick.angleOf(0) == Approx(-kPi / 2));
  CHECK(sick.angleOf(360) == Approx(kPi / 2));
  CHECK(sick.timeOffsetOf(360) == Approx(0.5 / 75.0 * 360 / 361));
}

TEST_CASE("beams measure the true range within the noise") {
  LidarOptions o = noiseless("rplidar_a2");
  o.range_noise_m = 0.01;
  LidarModel lidar(o, EffectsOptions{}, 1);
  const auto world = roundRoom();
  const LaserScan scan = sweep(lidar, world, Pose2(0, 0, 0));
  double sum2 = 0;
  for (float r : scan.ranges_m) sum2 += (r - 5.0) * (r - 5.0);
  const double rms = std::sqrt(sum2 / scan.size());
  CHECK(rms > 0.005);  // polygon walls sit within 0.05 mm of the circle
  CHECK(rms < 0.015);
}

TEST_CASE("a 2 degree lidar yaw offset rotates the scan by 2 degrees") {
  const auto world = wall();
  LidarModel ideal(noiseless("sick_lms"), EffectsOptions{}, 1);
  EffectsOptions rotated;
  rotated.lidar_mount_offset_xyyaw = {0, 0, degToRad(2.0)};
  LidarModel turned(noiseless("sick_lms"), rotated, 1);
  const LaserScan a = sweep(ideal, world, Pose2(0, 0, 0));
  const LaserScan b = sweep(turned, world, Pose2(0, 0, 0));
  // Beam i of the rotated scan looks where beam i+4 (0.5 deg spacing) of the ideal one does.
  for (int i = 100; i < 260; ++i) CHECK(b.ranges_m[i] == Approx(a.ranges_m[i + 4]).epsilon(1e-5));
}

TEST_CASE("range scale and bias change every valid range") {
  const auto world = roundRoom();
  EffectsOptions effects;
  effects.range_scale = 1.01;
  effects.range_bias_m = 0.05;
  LidarModel lidar(noiseless("rplidar_a2"), effects, 1);
  const LaserScan scan = sweep(lidar, world, Pose2(0, 0, 0));
  for (float r : scan.ranges_m) CHECK(r == Approx(5.0 * 1.01 + 0.05).margin(1e-4));
}

TEST_CASE("dropouts and out-of-range beams are no-returns") {
  LidarOptions o = noiseless("hokuyo_urg");  // 4 m: the room wall is out of reach
  LidarModel far(o, EffectsOptions{}, 1);
  const auto world = roundRoom();
  for (float r : sweep(far, world, Pose2(0, 0, 0)).ranges_m) CHECK(std::isinf(r));
  o = noiseless("rplidar_a2");
  o.dropout_probability = 0.25;
  LidarModel lossy(o, EffectsOptions{}, 1);
  int dropped = 0;
  for (float r : sweep(lossy, world, Pose2(0, 0, 0)).ranges_m) dropped += std::isnan(r);
  CHECK(dropped > 70);
  CHECK(dropped < 130);
}

TEST_CASE("an unstamped sweep captures beams one after another but publishes no beam times") {
  EffectsOptions effects;
  effects.unstamped_sweep_s = 0.06;
  LidarModel lidar(noiseless("hokuyo_urg"), effects, 1);
  CHECK(lidar.captureOffsetOf(0) == 0.0);
  CHECK(lidar.captureOffsetOf(681) == Approx(0.06));
  CHECK(lidar.captureOffsetOf(341) == Approx(0.03).margin(1e-4));
  const auto world = wall();
  for (float t : sweep(lidar, world, Pose2(0, 0, 0)).time_offset_s) CHECK(t == 0.0f);
  // Stamped sweeps publish the capture times; captured at once, every time is zero.
  LidarModel stamped(noiseless("hokuyo_urg"), EffectsOptions{}, 1);
  CHECK(stamped.finishSweep().time_offset_s.back() == Approx(stamped.captureOffsetOf(681)));
  EffectsOptions at_once;
  at_once.motion_distortion = false;
  CHECK(LidarModel(noiseless("hokuyo_urg"), at_once, 1).captureOffsetOf(681) == 0.0);
  effects.unstamped_sweep_s = 0.2;  // longer than the 0.1 s scan period
  CHECK_THROWS_AS(LidarModel(noiseless("hokuyo_urg"), effects, 1), std::invalid_argument);
}

}  // namespace cairn::sim

namespace cairn::sim {

TEST_CASE("sunlight bursts spray short returns within one sector for their duration, and none while off") {
  const SegmentWorld room = roundRoom();
  LidarOptions o = noiseless("rplidar_a2");
  o.sunlight_bursts.bursts_per_minute = 60.0;  // one a second on average
  o.sunlight_bursts.duration_s = 0.5;
  o.sunlight_bursts.width_deg = 20.0;
  o.sunlight_bursts.beam_probability = 0.5;
  LidarModel lidar(o, EffectsOptions{}, 11);
  int burst_sweeps = 0, clean_sweeps = 0, burst_beams = 0;
  int spurious_in = 0, spurious_out = 0, wall_lost = 0, wall_beams = 0;
  for (int k = 0; k < 300; ++k) {  // 30 s at 10 Hz
    lidar.startSweep(static_cast<Utime>(k) * 100'000);
    for (int i = 0; i < lidar.spec().num_beams; ++i) lidar.castBeam(i, room, Pose2(0, 0, 0.01 * k));
    const LaserScan scan = lidar.finishSweep();
    // The feature extractor's filter (configs/feature_extractor.yaml) on the same sweep.
    LaserScan filtered = scan;
    sensors::IsolatedBeamFilterOptions filter;
    filter.enabled = true;
    sensors::removeIsolatedBeams(&filtered, filter);
    for (size_t i = 0; i < scan.size(); ++i) {
      const bool spurious = scan.ranges_m[i] < 4.9f;
      spurious_in += spurious ? 1 : 0;
      spurious_out += spurious && std::isfinite(filtered.ranges_m[i]) ? 1 : 0;
      wall_lost += !spurious && std::isfinite(scan.ranges_m[i]) && !std::isfinite(filtered.ranges_m[i]) ? 1 : 0;
      wall_beams += !spurious && std::isfinite(scan.ranges_m[i]) ? 1 : 0;
    }
    std::vector<double> short_angles;
    for (size_t i = 0; i < scan.size(); ++i) {
      if (scan.ranges_m[i] < 4.9f) short_angles.push_back(wrapAngle(scan.angles_rad[i] + 0.01 * k));  // world frame
    }
    if (!lidar.inSunlightBurst()) {
      CHECK(short_angles.empty());
      ++clean_sweeps;
      continue;
    }
    ++burst_sweeps;
    // All within one 20-degree sector: spread about their circular mean.
    double sx = 0, sy = 0;
    for (double a : short_angles) sx += std::cos(a), sy += std::sin(a);
    const double mean = std::atan2(sy, sx);
    for (double a : short_angles) CHECK(std::abs(wrapAngle(a - mean)) <= degToRad(20.0));
    CHECK(short_angles.size() <= 23);  // ~22 beams in the sector, half of them hit
    burst_beams += static_cast<int>(short_angles.size());
  }
  CHECK(burst_beams > 8 * burst_sweeps);
  CHECK(burst_beams < 14 * burst_sweeps);
  CHECK(burst_sweeps >= 40);  // ~0.5 s of every ~1.5 s
  CHECK(clean_sweeps >= 100);
  INFO("spurious returns " << spurious_in << ", left by the filter " << spurious_out << "; wall beams " << wall_beams
                           << ", lost " << wall_lost);
  CHECK(spurious_out < 0.2 * spurious_in);
  CHECK(wall_lost < 0.005 * wall_beams);  // 0.19 %: wall beams between spurious ones in a burst
}

}  // namespace cairn::sim
