#pragma once

// What every run of cairn-calibrate shares: the declared configs, the log's data, and a
// SLAM run over the log as the stack would have recorded it with a given model (odometry
// re-integrated, scan stamps moved, sweeps de-skewed, ranges corrected, the lidar mount),
// read back as a reference in the declared base frame, at the original scan stamps and in
// the world the declared ranges make.

#include <string>
#include <vector>

#include "calib/model.h"
#include "calibrate_config.h"
#include "log_input.h"
#include "mapper_options.h"

namespace cairn::calibrate {

struct SlamRun {
  io::Trajectory slam;       // as cairn-mapper wrote it
  io::Trajectory reference;  // declared base frame, original stamps, declared ranges' world
  std::vector<LaserScan> scans;  // the scans to analyse against it (de-skewed where they carry beam times)
};

class Session {
 public:
  // Throws options::Error for bad configs and std::runtime_error for unreadable input.
  Session(const std::string& log_path, const std::string& config_dir, const std::string& work_dir,
          const std::string& mapper_executable, bool keep_work);

  // SLAM with `model`; positions[i] is where the base was at wheel sample i (for a slip
  // region; may be empty). Files go to work_dir/PREFIX*.
  SlamRun slamWith(const calib::ModelState& model, const std::vector<Eigen::Vector2d>& positions,
                   const std::string& prefix) const;
  // SLAM as the stack ran it: the declared model, the scans as stamped (no de-skew).
  io::Trajectory slamAsRecorded() const;

  const calib::DeclaredModel& declared() const { return declared_; }
  const CalibrateConfig& config() const { return config_; }
  LogInput& input() { return input_; }
  const LogInput& input() const { return input_; }
  const std::string& logPath() const { return log_path_; }
  const std::string& configDir() const { return config_dir_; }

 private:
  std::string log_path_, config_dir_, work_dir_, mapper_executable_, mapper_config_;
  bool keep_work_;
  sensors::DiffDriveParameters odometry_;
  mapper::MapperProcessOptions mapper_;
  CalibrateConfig config_;
  calib::DeclaredModel declared_;
  LogInput input_;
};

}  // namespace cairn::calibrate
