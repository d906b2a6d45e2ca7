#pragma once

// An effect the declared robot model may lack: a few parameters with the values that
// mean "no effect", a prior, and the stages of the prediction it changes. The
// calibrator predicts what SLAM saw (the motion of the declared base frame between two
// scans) and what the gyro measured from the wheel travel and the declared model, fed
// through the active effects; the residual is the measurement minus that prediction.
// A new effect is one subclass and one line in makeEffect().

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/pose2.h"
#include "sensors/wheel_odometry.h"

namespace cairn::calib {

// The model the stack ran with.
struct DeclaredModel {
  sensors::DiffDriveParameters odometry;
  Pose2 T_base_laser;
  double lidar_latency_correction_s = 0.0;  // the lidar driver's, when the log was recorded
  double lidar_range_scale = 1.0;           // and its range calibration
  double lidar_range_bias_m = 0.0;
};

// Where a corrected value belongs: `file` is the stack's config file, relative to
// configs/, of the process that reads the key (drivers/base.yaml: cairn-base-driver,
// drivers/lidar.yaml: cairn-lidar-driver, fusion.yaml: cairn-fusion), or mapper.yaml, the
// cairn-mapper config of the calibrator's config directory; `key` is its dotted key there. tests/calib loads every patched key with
// that process's strict options. An effect no process can apply goes to kCalibratorOnly.
// The patch's section for effects no process of the stack applies (a slip region, the
// sweep of a lidar without beam times): cairn-calibrate --apply reads them.
inline constexpr const char* kCalibratorOnly = "cairn-calibrate";

struct PatchEntry {
  std::string file;
  std::string key;
  std::vector<double> value;
};

// A reported quantity, derived from the effect's parameters (e.g. a radius in metres
// from a scale factor).
struct ReportedValue {
  std::string name;
  double value = 0.0;
};

class Effect {
 public:
  explicit Effect(const DeclaredModel& declared) : declared_(declared) {}
  virtual ~Effect() = default;

  virtual std::string name() const = 0;
  virtual std::string description() const = 0;
  virtual std::vector<std::string> parameterNames() const = 0;
  virtual std::vector<double> identity() const = 0;
  virtual std::vector<double> priorStddev() const = 0;
  size_t size() const { return identity().size(); }
  // The degrees of freedom the data chose, for the BIC and the held-out judgement: the
  // parameters, and what was picked to propose the effect (a slip region's box).
  virtual int freeParameters() const { return static_cast<int>(size()); }

  // Prediction stages; p holds this effect's parameters.
  // The odometry time at which the base was where a scan stamped t_scan_s was taken.
  virtual double odometryTime(const double* /*p*/, double t_scan_s) const { return t_scan_s; }
  // The true travel of each wheel for the declared travel, at map position p_map.
  virtual void wheels(const double* /*p*/, const Eigen::Vector2d& /*p_map*/, double* /*left_m*/,
                      double* /*right_m*/) const {}
  virtual double trackWidth(const double* /*p*/, double track_width_m) const { return track_width_m; }
  // The increment of the declared base frame, as SLAM sees it, for a true base increment.
  virtual Pose2 slamIncrement(const double* /*p*/, const Pose2& T_base_increment) const { return T_base_increment; }
  // Gyro: measured = scale * true + bias.
  virtual void gyro(const double* /*p*/, double* /*scale*/, double* /*bias_radps*/) const {}
  // An effect on the scans alone (range bias): the odometry residuals cannot see it; it is
  // fitted and scored on the scan-to-map residuals instead (scan_residuals.h).
  virtual bool scanOnly() const { return false; }

  virtual std::vector<ReportedValue> report(const double* p) const = 0;
  virtual std::vector<PatchEntry> patch(const double* p) const = 0;

 protected:
  DeclaredModel declared_;
};

// Names of the built-in effects, in the order candidates are tried.
std::vector<std::string> builtinEffectNames();
// Throws std::invalid_argument for an unknown name.
std::unique_ptr<Effect> makeEffect(const std::string& name, const DeclaredModel& declared);

}  // namespace cairn::calib
