#pragma once

// What the calibrator reads from a log, without any bus type: cumulative wheel travel
// under the declared model, gyro yaw rates, the SLAM reference trajectory and, where a
// simulator wrote it, the ground truth.

#include <optional>
#include <vector>

#include "core/laser_scan.h"
#include "core/pose2.h"
#include "core/time.h"
#include "io/stamped_pose.h"
#include "sensors/wheel_odometry.h"

namespace cairn::calib {

// Cumulative travel of each wheel since the first sample, in metres under the declared
// radii. Ticks convert exactly; a log with only odometry poses gives the wheel travel
// the declared model would have needed to produce them.
struct WheelSample {
  Utime utime = 0;
  double left_m = 0.0;
  double right_m = 0.0;
};

struct GyroSample {
  Utime utime = 0;
  double yaw_rate_radps = 0.0;
};

struct CalibData {
  std::vector<WheelSample> wheels;
  std::vector<GyroSample> gyro;
  io::Trajectory reference;    // T_map_base from SLAM at scan stamps
  io::Trajectory ground_truth; // T_world_base, empty for real data
  std::vector<LaserScan> scans; // for the scan-to-map residuals (no per-beam times or intensities)
};

// Appends one tick reading (cumulative counters) as wheel travel; the first reading is
// the zero. Counters that jump by more than `max_jump_ticks` are bad input: skipped and
// counted in *bad.
class TickAccumulator {
 public:
  explicit TickAccumulator(sensors::DiffDriveParameters declared, int64_t max_jump_ticks = 1 << 20)
      : declared_(declared), max_jump_ticks_(max_jump_ticks) {}
  void add(Utime utime, int64_t left_ticks, int64_t right_ticks, std::vector<WheelSample>* out, int* bad);

 private:
  sensors::DiffDriveParameters declared_;
  int64_t max_jump_ticks_;
  std::optional<int64_t> last_left_, last_right_;
  Utime last_utime_ = 0;
  double left_m_ = 0.0, right_m_ = 0.0;
};

// The same from odometry poses T_odom_base: the forward distance and heading change of
// each increment, split into left and right wheel travel with the declared track width.
class OdometryAccumulator {
 public:
  explicit OdometryAccumulator(double declared_track_width_m) : track_width_m_(declared_track_width_m) {}
  void add(Utime utime, const Pose2& T_odom_base, std::vector<WheelSample>* out, int* bad);

 private:
  double track_width_m_;
  std::optional<Pose2> last_;
  Utime last_utime_ = 0;
  double left_m_ = 0.0, right_m_ = 0.0;
};

// Cumulative wheel travel against time in seconds since `epoch` (so that differences
// of a few microseconds survive in a double), with linear interpolation that clamps at
// the ends.
class WheelTrack {
 public:
  struct Point {
    double t_s;
    double left_m;
    double right_m;
  };
  WheelTrack(const std::vector<WheelSample>& samples, Utime epoch);
  const std::vector<Point>& points() const { return points_; }
  bool covers(double t0_s, double t1_s) const;
  // Index of the first point with time > t (points().size() if none).
  size_t upperBound(double t_s) const;
  Point at(double t_s) const;

 private:
  std::vector<Point> points_;
};

}  // namespace cairn::calib
