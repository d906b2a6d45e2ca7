#include "calibration_session.h"

#include <filesystem>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include "calib/sensor_effects.h"
#include "calib/selection.h"
#include "log_rewrite.h"
#include "mapper_child.h"

namespace cairn::calibrate {
namespace {

template <class T> double parameterOf(const calib::ModelState& model, double identity) {
  size_t k = 0;
  return model.find<T>(&k) ? model.parameters[k][0] : identity;
}

}  // namespace

Session::Session(const std::string& log_path, const std::string& config_dir, const std::string& work_dir,
                 const std::string& mapper_executable, bool keep_work)
    : log_path_(log_path), config_dir_(config_dir), work_dir_(work_dir), mapper_executable_(mapper_executable),
      keep_work_(keep_work) {
  namespace fs = std::filesystem;
  const fs::path dir(config_dir);
  mapper_config_ = (dir / "mapper.yaml").string();
  odometry_ = options::loadFile<sensors::DiffDriveParameters>((dir / "odometry.yaml").string());
  mapper_ = options::loadFile<mapper::MapperProcessOptions>(mapper_config_);
  config_ = options::loadFile<CalibrateConfig>((dir / "calibrate.yaml").string());
  const auto& selection = config_.calibration.selection;
  std::vector<std::string> names = selection.candidates;
  for (const auto& group : selection.coupled) names.insert(names.end(), group.begin(), group.end());
  for (const auto& name : names) {
    if (name == "region_slip") continue;  // needs a box: proposed from the residuals
    calib::makeEffect(name, {});          // throws for an unknown name before any work is done
  }
  // The calibrator needs the declared mount itself (it estimates corrections to it): an empty
  // one (the mapper's "from TF_STATIC") is a configuration error here.
  const auto mount = mapper_.process.declaredMount();
  if (!mount) throw std::runtime_error("mapper.yaml: process.lidar_mount_xyyaw must be declared ([x, y, yaw]) for calibration");
  declared_ = calib::DeclaredModel{odometry_, *mount, config_.stack.lidar_latency_correction_s,
                                   config_.stack.lidar_range_scale, config_.stack.lidar_range_bias_m};
  input_ = readLogInput(log_path, config_.channels, mapper_.process.scan_channel, mapper_.process.odometry_channel,
                        odometry_);
  spdlog::info("calibrate: {} wheel samples from {}, {} gyro samples, {} scans (mean in-sweep time {:.4f} s, {}), {} "
               "ground-truth poses, {} bad messages",
               input_.data.wheels.size(), input_.wheel_source, input_.data.gyro.size(), input_.scans,
               input_.scan_time_shift_s, input_.has_beam_times ? "beam times given" : "no beam times",
               input_.data.ground_truth.size(), input_.bad_messages);
  fs::create_directories(work_dir_);
}

io::Trajectory Session::slamAsRecorded() const {
  const std::string prefix = (std::filesystem::path(work_dir_) / "declared").string();
  RewriteRequest rewrite;
  rewrite.input = log_path_;
  rewrite.output = prefix + ".lcmlog";
  rewrite.scan_channel = mapper_.process.scan_channel;
  rewrite.odometry_channel = mapper_.process.odometry_channel;
  rewrite.odometry = calib::deadReckoning({}, input_.data.wheels, {}, odometry_.track_width_m);
  rewriteLog(rewrite);
  const io::Trajectory slam = runMapper({mapper_executable_, mapper_config_, rewrite.output, prefix});
  if (!keep_work_) std::filesystem::remove(rewrite.output);
  return slam;
}

SlamRun Session::slamWith(const calib::ModelState& model, const std::vector<Eigen::Vector2d>& positions,
                          const std::string& name) const {
  size_t k = 0;
  Pose2 T_base_laser_used = declared_.T_base_laser;
  if (const auto* mount = model.find<calib::LidarMountEffect>(&k)) {
    T_base_laser_used = mount->trueMount(model.parameters[k].data());
  }
  const double time_offset_s = parameterOf<calib::TimeOffsetEffect>(model, 0.0);
  // The range calibration found so far goes into the scans SLAM sees; its world is then
  // the true one, and the reference is scaled back to the declared ranges' world below.
  const double range_scale = parameterOf<calib::RangeScaleEffect>(model, 1.0);

  const std::string prefix = (std::filesystem::path(work_dir_) / name).string();
  // Scans restamped at the odometry time of their mid-sweep: the mapper takes its
  // odometry prior at the scan stamp, and a prior from another time pulls the
  // reference towards the odometry it is meant to check.
  const double scan_shift_s = input_.scan_time_shift_s - time_offset_s;
  RewriteRequest rewrite;
  rewrite.input = log_path_;
  rewrite.output = prefix + ".lcmlog";
  rewrite.scan_channel = mapper_.process.scan_channel;
  rewrite.odometry_channel = mapper_.process.odometry_channel;
  rewrite.odometry = calib::deadReckoning(model, input_.data.wheels, positions, odometry_.track_width_m);
  rewrite.scan_shift_s = scan_shift_s;
  // De-skewed sweeps: SLAM's pose of a sweep is then the pose at the stamp
  // (calib/deskew.h); the scan-to-map residuals use the same sweeps.
  SlamRun run;
  std::vector<LaserScan> deskewed;
  if (config_.deskew_scans) {
    rewrite.deskew = true;
    rewrite.mid_sweep_s = input_.scan_time_shift_s;
    rewrite.T_base_laser = T_base_laser_used;
    rewrite.deskewed_scans = &deskewed;
  }
  rewrite.range_scale = range_scale;
  rewrite.range_bias_m = parameterOf<calib::RangeBiasEffect>(model, 0.0);
  rewrite.sweep_s = parameterOf<calib::LidarSweepEffect>(model, 0.0);
  rewriteLog(rewrite);
  if (rewrite.deskew_failures > 0) {
    spdlog::info("calibrate: {}: {} scans outside the odometry left as recorded", name, rewrite.deskew_failures);
  }
  writeMapperConfig(prefix + "_mapper.yaml", mapper_config_,
                    {T_base_laser_used.x(), T_base_laser_used.y(), T_base_laser_used.yaw()});
  run.slam = runMapper({mapper_executable_, prefix + "_mapper.yaml", rewrite.output, prefix});
  if (!keep_work_) std::filesystem::remove(rewrite.output);

  // The reference in the declared base frame and at the original scan stamps, so that
  // every pass measures the effects against the declared model (and in the world the
  // declared ranges make).
  const Pose2 T_used_declared = T_base_laser_used * declared_.T_base_laser.inverse();
  for (const auto& p : run.slam) {
    const Pose2 T = p.pose * T_used_declared;
    run.reference.push_back(
        {p.utime - secondsToUtime(scan_shift_s), Pose2(range_scale * T.x(), range_scale * T.y(), T.yaw())});
  }
  // Scans without beam times are analysed as recorded: a sweep is fitted on them whole.
  run.scans = config_.deskew_scans && input_.has_beam_times ? std::move(deskewed) : input_.data.scans;
  return run;
}

}  // namespace cairn::calibrate
