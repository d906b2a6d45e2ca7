#include "io/carmen_parse.h"

#include <cmath>

#include "core/angles.h"
#include "io/tokens.h"

namespace cairn::io::carmen {
namespace {

// Walks the fields of one line; every read names the field when it fails.
class Fields {
 public:
  explicit Fields(const Tokens& tokens) : tokens_(tokens) {}

  bool number(const char* name, double* out) {
    if (pos_ >= tokens_.size()) return fail(std::string("too few fields: missing ") + name);
    const auto value = parseFinite(tokens_[pos_]);
    if (!value) return fail(std::string("bad ") + name + " '" + std::string(tokens_[pos_]) + "'");
    *out = *value;
    ++pos_;
    return true;
  }

  bool count(const char* name, size_t* out) {
    double value = 0;
    if (!number(name, &value)) return false;
    if (value < 0 || value != std::floor(value) || value > 100000) return fail(std::string("bad count ") + name);
    *out = static_cast<size_t>(value);
    return true;
  }

  bool numbers(const char* name, size_t n, std::vector<double>* out) {
    if (pos_ + n > tokens_.size()) return fail(std::string("too few fields: ") + name + " needs " + std::to_string(n));
    if (!parseFiniteRange(tokens_, pos_, n, out)) return fail(std::string("bad value (NaN or not a number) in ") + name);
    pos_ += n;
    return true;
  }

  bool pose(const char* name, Pose2* out) {
    std::vector<double> v;
    if (!numbers(name, 3, &v)) return false;
    *out = Pose2(v[0], v[1], v[2]);
    return true;
  }

  // "ipc_timestamp ipc_hostname logger_timestamp", or one timestamp in old logs.
  bool stamp(CarmenStamp* out) {
    const size_t left = tokens_.size() - pos_;
    if (left == 1) {
      if (!number("timestamp", &out->ipc_s)) return false;
      out->logger_s = out->ipc_s;
      return true;
    }
    if (left != 3) return fail("expected 'ipc_timestamp hostname logger_timestamp' at the end, found " +
                               std::to_string(left) + " fields");
    if (!number("ipc_timestamp", &out->ipc_s)) return false;
    out->host = std::string(tokens_[pos_++]);
    return number("logger_timestamp", &out->logger_s);
  }

  bool fail(std::string error) {
    error_ = std::move(error);
    return false;
  }
  const std::string& error() const { return error_; }

 private:
  const Tokens& tokens_;
  size_t pos_ = 1;  // after the tag
  std::string error_;
};

bool endsWith(std::string_view tag, char c) { return !tag.empty() && tag.back() == c; }

// The block shared by ROBOTLASER and RAWLASER: geometry, ranges and remissions.
bool laserBlock(Fields& f, CarmenLaser* laser) {
  double laser_type = 0, accuracy = 0, remission_mode = 0;
  size_t n = 0, num_remissions = 0;
  return f.number("laser_type", &laser_type) && f.number("start_angle", &laser->start_angle_rad) &&
         f.number("field_of_view", &laser->fov_rad) && f.number("angular_resolution", &laser->angular_resolution_rad) &&
         f.number("maximum_range", &laser->max_range_m) && f.number("accuracy", &accuracy) &&
         f.number("remission_mode", &remission_mode) && f.count("num_readings", &n) &&
         f.numbers("range_readings", n, &laser->ranges_m) && f.count("num_remissions", &num_remissions) &&
         f.numbers("remission_values", num_remissions, &laser->remissions);
}

template <class T> Parsed<T> result(bool ok, const Fields& f, T value) {
  if (ok) return value;
  return f.error();
}

}  // namespace

Parsed<CarmenLaser> parseFlaser(const Tokens& tokens) {
  CarmenLaser laser;
  laser.tag = std::string(tokens[0]);
  laser.rear = tokens[0] == "RLASER";
  Fields f(tokens);
  size_t n = 0;
  const bool ok = f.count("num_readings", &n) && f.numbers("range_readings", n, &laser.ranges_m) &&
                  f.pose("x y theta", &laser.T_odom_laser) && f.pose("odom_x odom_y odom_theta", &laser.T_odom_base) &&
                  f.stamp(&laser.stamp);
  // FLASER has no geometry: 180 degrees, first beam to the right.
  laser.has_poses = true;
  laser.fov_rad = kPi;
  laser.start_angle_rad = -kPi / 2;
  laser.angular_resolution_rad = n > 1 ? kPi / static_cast<double>(n - 1) : 0.0;
  return result(ok, f, std::move(laser));
}

Parsed<CarmenLaser> parseRobotLaser(const Tokens& tokens) {
  CarmenLaser laser;
  laser.tag = std::string(tokens[0]);
  laser.rear = endsWith(tokens[0], '2');
  laser.has_poses = true;
  Fields f(tokens);
  std::vector<double> motion;  // laser_tv laser_rv forward_safety_dist side_safety_dist turn_axis
  const bool ok = laserBlock(f, &laser) && f.pose("laser_pose", &laser.T_odom_laser) &&
                  f.pose("robot_pose", &laser.T_odom_base) && f.numbers("velocities and safety distances", 5, &motion) &&
                  f.stamp(&laser.stamp);
  return result(ok, f, std::move(laser));
}

Parsed<CarmenLaser> parseRawLaser(const Tokens& tokens) {
  CarmenLaser laser;
  laser.tag = std::string(tokens[0]);
  laser.rear = !endsWith(tokens[0], '1');
  Fields f(tokens);
  const bool ok = laserBlock(f, &laser) && f.stamp(&laser.stamp);
  return result(ok, f, std::move(laser));
}

Parsed<CarmenOdom> parseOdom(const Tokens& tokens) {
  CarmenOdom odom;
  Fields f(tokens);
  const bool ok = f.pose("x y theta", &odom.T_odom_base) && f.number("tv", &odom.tv_mps) &&
                  f.number("rv", &odom.rv_radps) && f.number("accel", &odom.accel_mps2) && f.stamp(&odom.stamp);
  return result(ok, f, std::move(odom));
}

Parsed<CarmenParam> parseParam(const Tokens& tokens) {
  if (tokens.size() < 3) return std::string("too few fields: PARAM needs a name and a value");
  return CarmenParam{std::string(tokens[1]), std::string(tokens[2])};
}

}  // namespace cairn::io::carmen
