#pragma once

// A rotating 2D lidar: presets for common sensors, per-beam capture times within the
// sweep, range noise, dropouts, no-return beams and optional sunlight noise.

#include <random>
#include <string>
#include <vector>

#include "core/laser_scan.h"
#include "core/options.h"
#include "core/pose2.h"
#include "sim/effects.h"
#include "sim/world.h"

namespace cairn::sim {

// The geometry and timing of one sensor type.
struct LidarSpec {
  double fov_deg = 360.0;
  int num_beams = 360;
  double rate_hz = 10.0;
  double range_min_m = 0.15;
  double range_max_m = 12.0;
  template <class V> void visit(V& v) {
    v("fov_deg", fov_deg, options::Range(1.0, 360.0));
    v("num_beams", num_beams, options::Range(2, 100000));
    v("rate_hz", rate_hz, options::Range(0.1, 1000.0));
    v("range_min_m", range_min_m, options::Range(0.0, 1000.0));
    v("range_max_m", range_max_m, options::Range(0.01, 1000.0));
  }
  bool isValid(std::string* error) const {
    if (range_min_m < range_max_m) return true;
    *error = "range_min_m must be below range_max_m";
    return false;
  }
  double angleOf(int beam) const;
  // Time from the first beam to `beam`; a sweep of fov_deg takes fov/360 of a turn.
  double timeOffsetOf(int beam) const;
};

// The sun in the lidar's field of view outdoors: now and then, for a few seconds, beams
// pointing within half a width of the sun's azimuth (fixed in the world frame, drawn per
// burst) return at random short ranges. Off while bursts_per_minute is 0.
struct SunlightBurstOptions {
  double bursts_per_minute = 0.0;
  double duration_s = 2.0;
  double width_deg = 20.0;
  double beam_probability = 0.5;  // of each beam inside the sector during a burst
  template <class V> void visit(V& v) {
    v("bursts_per_minute", bursts_per_minute, options::Range(0.0, 600.0));
    v("duration_s", duration_s, options::Range(0.01, 600.0));
    v("width_deg", width_deg, options::Range(0.1, 360.0));
    v("beam_probability", beam_probability, options::Range(0.0, 1.0));
  }
};

struct LidarOptions {
  std::string model = "rplidar_a2";  // a preset, or "custom" to use `custom`
  LidarSpec custom;
  double range_noise_m = 0.01;
  double dropout_probability = 0.0;
  double sunlight_probability = 0.0;  // a beam returns a random short range
  SunlightBurstOptions sunlight_bursts;
  options::XyYaw mount_xyyaw{0.0, 0.0, 0.0};  // declared T_base_laser
  template <class V> void visit(V& v) {
    v("model", model, options::OneOf{"rplidar_a2", "sick_lms", "sick_lms_1deg", "hokuyo_urg", "custom"});
    v("custom", custom);
    v("range_noise_m", range_noise_m, options::Range(0.0, 1.0));
    v("dropout_probability", dropout_probability, options::Range(0.0, 1.0));
    v("sunlight_probability", sunlight_probability, options::Range(0.0, 1.0));
    v("sunlight_bursts", sunlight_bursts);
    v("mount_xyyaw", mount_xyyaw);
  }
  LidarSpec spec() const;
  Pose2 declaredMount() const { return mount_xyyaw.pose(); }
};

// Builds one sweep beam by beam; the simulator calls castBeam as time reaches each
// beam's capture time, with the true robot pose at that instant.
class LidarModel {
 public:
  LidarModel(LidarOptions options, const EffectsOptions& effects, uint32_t seed);

  const LidarSpec& spec() const { return spec_; }
  Pose2 trueMount() const { return true_mount_; }
  // When `beam` is captured, in seconds after the sweep starts (what the published scan
  // says only when the sweep is stamped).
  double captureOffsetOf(int beam) const;

  void startSweep(Utime capture_utime);
  // The range of `beam` from the true base pose T_world_base (noise and effects applied).
  void castBeam(int beam, const World& world, const Pose2& T_world_base);
  // The finished sweep, stamped with the first beam's capture time plus latency.
  LaserScan finishSweep() const;
  // Whether the sweep being built is inside a sunlight burst (for tests and logs).
  bool inSunlightBurst() const { return burst_end_utime_ > scan_.utime - latency_us_; }

 private:
  float measure(double true_range);
  // A spurious return between the sensor's minimum range and `below_m`.
  float shortRange(double below_m);

  LidarOptions options_;
  LidarSpec spec_;
  Pose2 true_mount_;
  double range_scale_, range_bias_m_;
  Utime latency_us_;
  bool distortion_;
  double unstamped_sweep_s_;
  LaserScan scan_;
  std::mt19937 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  Utime burst_end_utime_ = 0;  // the current burst's end (capture time)
  double burst_azimuth_rad_ = 0.0;
};

}  // namespace cairn::sim
