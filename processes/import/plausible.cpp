#include "plausible.h"

#include <cmath>
#include <sstream>

#include "io/plausibility.h"

namespace cairn::import {
namespace {

constexpr double kMaxPosition_m = io::kMaxPlausibleCoordinate_m;
constexpr double kMaxSpeed_mps = 100.0;
constexpr double kMaxTurnRate_radps = 100.0;
constexpr double kMaxAcceleration_mps2 = 1000.0;
constexpr double kMaxRange_m = 1e5;
constexpr double kMaxAngle_rad = 10.0;
constexpr double kMaxCovariance = 1e12;

// Collects the first problem; later checks are skipped once one is found.
class Checks {
 public:
  Checks& within(const char* name, double value, double lo, double hi) {
    if (problem_.empty() && !(value >= lo && value <= hi)) {
      std::ostringstream out;
      out << name << " = " << value;
      problem_ = out.str();
    }
    return *this;
  }
  Checks& magnitude(const char* name, double value, double limit) { return within(name, value, -limit, limit); }
  // A non-finite value passes where the type allows it; a finite one must be within the limit.
  Checks& magnitudeOrNonFinite(const char* name, double value, double limit) {
    return std::isfinite(value) ? magnitude(name, value, limit) : *this;
  }
  template <size_t N> Checks& magnitudes(const char* name, const double (&values)[N], double limit) {
    for (double v : values) magnitude(name, v, limit);
    return *this;
  }
  Checks& stamp(Utime utime) {
    if (problem_.empty() && (utime < 0 || utime > kMaxPlausibleUtime)) problem_ = "utime = " + std::to_string(utime);
    return *this;
  }
  std::string problem() const { return problem_; }

 private:
  std::string problem_;
};

}  // namespace

Utime secondsToPlausibleUtime(double seconds) {
  if (!(seconds >= 0.0 && io::plausibleStamp(seconds))) return -1;
  return secondsToUtime(seconds);
}

std::string implausibleRanges(const std::vector<double>& ranges_m) {
  Checks c;
  for (double r : ranges_m) c.magnitudeOrNonFinite("ranges_m", r, kMaxRange_m);
  return c.problem();
}

std::string implausiblePose(const std::string& name, const Pose2& pose) {
  Checks c;
  c.magnitude("x", pose.x(), kMaxPosition_m).magnitude("y", pose.y(), kMaxPosition_m);
  const std::string problem = c.problem();
  return problem.empty() ? problem : name + " " + problem;
}

std::string implausible(const cairn::laser_scan_t& msg) {
  Checks c;
  c.stamp(msg.utime).within("range_min_m", msg.range_min_m, 0.0, kMaxRange_m);
  c.within("range_max_m", msg.range_max_m, 0.0, kMaxRange_m).within("scan_period_s", msg.scan_period_s, 0.0, 10.0);
  for (float r : msg.ranges_m) c.magnitudeOrNonFinite("ranges_m", r, kMaxRange_m);
  for (float a : msg.angles_rad) c.magnitude("angles_rad", a, kMaxAngle_rad);
  for (float t : msg.time_offset_s) c.magnitude("time_offset_s", t, 10.0);
  for (float i : msg.intensities) c.magnitude("intensities", i, 1e30);
  return c.problem();
}

std::string implausible(const cairn::wheel_odometry_t& msg) {
  Checks c;
  c.stamp(msg.utime).magnitude("x_m", msg.x_m, kMaxPosition_m).magnitude("y_m", msg.y_m, kMaxPosition_m);
  c.magnitude("yaw_rad", msg.yaw_rad, kMaxAngle_rad).magnitude("vx_mps", msg.vx_mps, kMaxSpeed_mps);
  c.magnitude("vy_mps", msg.vy_mps, kMaxSpeed_mps).magnitude("yaw_rate_radps", msg.yaw_rate_radps, kMaxTurnRate_radps);
  c.magnitudes("pose_covariance", msg.pose_covariance, kMaxCovariance);
  c.magnitudes("twist_covariance", msg.twist_covariance, kMaxCovariance);
  return c.problem();
}

std::string implausible(const cairn::imu_t& msg) {
  Checks c;
  c.stamp(msg.utime).magnitudes("orientation_wxyz", msg.orientation_wxyz, 2.0);
  c.magnitudes("angular_velocity_radps", msg.angular_velocity_radps, kMaxTurnRate_radps);
  c.magnitudes("linear_acceleration_mps2", msg.linear_acceleration_mps2, kMaxAcceleration_mps2);
  c.magnitudes("orientation_covariance", msg.orientation_covariance, kMaxCovariance);
  c.magnitudes("angular_velocity_covariance", msg.angular_velocity_covariance, kMaxCovariance);
  c.magnitudes("linear_acceleration_covariance", msg.linear_acceleration_covariance, kMaxCovariance);
  return c.problem();
}

std::string implausible(const cairn::gps_fix_t& msg) {
  Checks c;
  c.stamp(msg.utime).within("latitude_deg", msg.latitude_deg, -90.0, 90.0);
  c.within("longitude_deg", msg.longitude_deg, -180.0, 180.0).within("altitude_m", msg.altitude_m, -1e4, 1e5);
  c.magnitudes("position_covariance_m2", msg.position_covariance_m2, kMaxCovariance);
  return c.problem();
}

std::string implausible(const cairn::wheel_ticks_t& msg) { return Checks().stamp(msg.utime).problem(); }

std::string implausible(const cairn::static_transform_t& msg) {
  Checks c;
  c.magnitude("x_m", msg.x_m, kMaxPosition_m).magnitude("y_m", msg.y_m, kMaxPosition_m);
  return c.magnitude("yaw_rad", msg.yaw_rad, kMaxAngle_rad).problem();
}

}  // namespace cairn::import
