#include "calibration_loop.h"

#include <algorithm>
#include <filesystem>

#include <spdlog/spdlog.h>

#include "calib/sensor_effects.h"
#include "log_input.h"
#include "log_rewrite.h"
#include "mapper_child.h"
#include "mapper_options.h"

namespace cairn::calibrate {
namespace {

template <class T> const T* findEffect(const calib::ModelState& model, size_t* index) {
  for (size_t k = 0; k < model.effects.size(); ++k) {
    if (auto* e = dynamic_cast<const T*>(model.effects[k].get())) {
      *index = k;
      return e;
    }
  }
  return nullptr;
}

std::vector<std::string> sortedNames(const calib::ModelState& model) {
  auto names = model.names();
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

calib::LoopReport runLoop(const LoopRequest& request) {
  namespace fs = std::filesystem;
  const fs::path dir(request.config_dir);
  const std::string mapper_config = (dir / "mapper.yaml").string();
  const auto odometry = options::loadFile<sensors::DiffDriveParameters>((dir / "odometry.yaml").string());
  const auto mapper = options::loadFile<mapper::MapperProcessOptions>(mapper_config);
  const auto config = options::loadFile<CalibrateConfig>((dir / "calibrate.yaml").string());
  for (const auto& name : config.calibration.selection.candidates) {
    if (name == "region_slip") continue;
    calib::makeEffect(name, {});  // throws for an unknown name before any work is done
  }
  const auto& m = mapper.process.lidar_mount_xyyaw;
  const calib::DeclaredModel declared{odometry, Pose2(m[0], m[1], m[2])};

  LogInput input = readLogInput(request.log_path, config.channels, mapper.process.scan_channel,
                                mapper.process.odometry_channel, odometry);
  spdlog::info("calibrate: {} wheel samples from {}, {} gyro samples, {} scans (mean in-sweep time {:.4f} s), {} "
               "ground-truth poses, {} bad messages",
               input.data.wheels.size(), input.wheel_source, input.data.gyro.size(), input.scans,
               input.scan_time_shift_s, input.data.ground_truth.size(), input.bad_messages);
  fs::create_directories(request.work_dir);

  calib::LoopReport report;
  report.log_path = request.log_path;
  report.config_dir = request.config_dir;
  report.declared = declared;
  calib::ModelState model;
  for (int pass = 0; pass < config.max_passes; ++pass) {
    size_t k = 0;
    Pose2 T_base_laser_used = declared.T_base_laser;
    if (const auto* mount = findEffect<calib::LidarMountEffect>(model, &k)) {
      T_base_laser_used = mount->trueMount(model.parameters[k].data());
    }
    const double time_offset_s = findEffect<calib::TimeOffsetEffect>(model, &k) ? model.parameters[k][0] : 0.0;

    const std::string prefix = (fs::path(request.work_dir) / ("pass" + std::to_string(pass))).string();
    RewriteRequest rewrite{request.log_path, prefix + ".lcmlog", mapper.process.scan_channel,
                           mapper.process.odometry_channel,
                           calib::deadReckoning(model, input.data.wheels, {}, odometry.track_width_m), -time_offset_s};
    rewriteLog(rewrite);
    writeMapperConfig(prefix + "_mapper.yaml", mapper_config,
                      {T_base_laser_used.x(), T_base_laser_used.y(), T_base_laser_used.yaw()});
    const io::Trajectory slam =
        runMapper({request.mapper_executable, prefix + "_mapper.yaml", rewrite.output, prefix});
    if (!request.keep_work) fs::remove(rewrite.output);

    // The reference in the declared base frame and at the original scan stamps, so that
    // every pass measures the effects against the declared model.
    const Pose2 T_used_declared = T_base_laser_used * declared.T_base_laser.inverse();
    input.data.reference.clear();
    for (const auto& p : slam) {
      input.data.reference.push_back({p.utime + secondsToUtime(time_offset_s), p.pose * T_used_declared});
    }
    const calib::PreparedData prepared = calib::prepare(input.data, input.scan_time_shift_s);
    calib::CalibrationResult result = calib::calibrate(prepared, declared, config.calibration);

    calib::LoopIteration iteration;
    iteration.index = pass;
    iteration.reference_poses = static_cast<int>(slam.size());
    iteration.effects = result.final_model.names();
    iteration.lag = result.lag;
    iteration.rounds = result.rounds;
    iteration.slam_truth = calib::truthMetrics(slam, input.data.ground_truth);
    report.iterations.push_back(iteration);
    std::string names;
    for (const auto& n : iteration.effects) names += (names.empty() ? "" : ", ") + n;
    spdlog::info("calibrate: pass {}: {} SLAM poses; effects: {}", pass, slam.size(), names.empty() ? "none" : names);

    report.converged = sortedNames(result.final_model) == sortedNames(model);
    model = result.final_model;
    report.final = std::move(result);
    if (report.converged) break;
  }
  return report;
}

}  // namespace cairn::calibrate
