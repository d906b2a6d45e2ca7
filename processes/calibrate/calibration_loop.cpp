#include "calibration_loop.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <spdlog/spdlog.h>

#include "calib/sensor_effects.h"
#include "calib/wheel_effects.h"
#include "io/tum.h"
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

// A pass settles the loop when it finds the effects of the pass before, each parameter
// within its standard deviation (or 1e-4) of the value that pass used.
bool settled(const calib::ModelState& previous, const calib::CalibrationResult& result) {
  if (sortedNames(previous) != sortedNames(result.final_model)) return false;
  // A slip region must also keep its box (each edge within 0.1 m).
  size_t a = 0, b = 0;
  const auto* slip_before = findEffect<calib::RegionSlipEffect>(previous, &a);
  const auto* slip_now = findEffect<calib::RegionSlipEffect>(result.final_model, &b);
  if (slip_before && slip_now && (slip_before->box() - slip_now->box()).cwiseAbs().maxCoeff() > 0.1) return false;
  for (const auto& e : result.effects) {
    for (size_t k = 0; k < previous.effects.size(); ++k) {
      if (previous.effects[k]->name() != e.name) continue;
      for (size_t i = 0; i < e.parameters.size(); ++i) {
        const double tolerance = std::isfinite(e.stddev[i]) ? std::max(e.stddev[i], 1e-4) : 1e-4;
        if (std::abs(e.parameters[i] - previous.parameters[k][i]) > tolerance) return false;
      }
    }
  }
  return true;
}

template <class ProcessOptions>
RewriteRequest rewriteRequest(const std::string& input, const std::string& output, const ProcessOptions& process,
                              io::Trajectory odometry, double scan_shift_s) {
  RewriteRequest r;
  r.input = input;
  r.output = output;
  r.scan_channel = process.scan_channel;
  r.odometry_channel = process.odometry_channel;
  r.odometry = std::move(odometry);
  r.scan_shift_s = scan_shift_s;
  return r;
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
    if (name == "region_slip") continue;  // needs a box: proposed from the residuals
    calib::makeEffect(name, {});  // throws for an unknown name before any work is done
  }
  const auto& m = mapper.process.lidar_mount_xyyaw;
  const calib::DeclaredModel declared{odometry, Pose2(m[0], m[1], m[2]), config.stack.lidar_latency_correction_s,
                                      config.stack.lidar_range_scale, config.stack.lidar_range_bias_m};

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

  // One pass of the loop against a reference in the declared base frame at the original
  // scan stamps: residuals, selection, fit, and the scan-to-map residuals of the reference.
  std::vector<Eigen::Vector2d> positions;  // where the base was at each wheel sample, by the last reference
  auto analyse = [&](int pass, const io::Trajectory& slam, const io::Trajectory& reference,
                     const std::vector<LaserScan>& scans) {
    input.data.reference = reference;
    const calib::PreparedData prepared = calib::prepare(input.data, input.scan_time_shift_s, &scans);
    positions = calib::positionsAt(prepared.reference, prepared.wheels);
    calib::CalibrationResult result = calib::calibrate(prepared, declared, config.calibration);
    calib::LoopIteration iteration;
    iteration.index = pass;
    iteration.reference_poses = static_cast<int>(slam.size());
    iteration.effects = result.effects;
    iteration.lag = result.lag;
    iteration.rounds = result.rounds;
    // Restamped scans: SLAM poses are stamped at their mid-sweep time on the odometry clock.
    iteration.slam_truth = calib::truthMetrics(slam, input.data.ground_truth);
    if (!prepared.reference.empty()) {
      // The held-out part's scans at this pass's SLAM poses: ranges as logged, and with
      // the range bias this pass found (if it found one).
      const double t1 = prepared.reference.back().t_s + 1.0;
      iteration.scan_residuals = calib::scanToMapResiduals(scans, prepared.reference, prepared.epoch,
                                                           input.scan_time_shift_s, declared.T_base_laser, {},
                                                           result.split_s, t1, config.calibration.scan_residuals);
      iteration.scan_residuals_fitted = iteration.scan_residuals;
      for (const auto& e : result.effects) {
        if (e.name != "range_bias") continue;
        iteration.scan_residuals_fitted = calib::scanToMapResiduals(
            scans, prepared.reference, prepared.epoch, input.scan_time_shift_s, declared.T_base_laser,
            {1.0, -e.parameters[0]}, result.split_s, t1, config.calibration.scan_residuals);
      }
    }
    std::string names;
    for (const auto& e : iteration.effects) {
      names += (names.empty() ? "" : "; ") + e.name;
      for (const auto& v : e.reported) names += " " + v.name + "=" + std::to_string(v.value);
    }
    spdlog::info("calibrate: pass {}: {} SLAM poses; held-out scan-to-map residual RMS {:.4f} m ({} of {} beams), "
                 "{:.4f} m with this pass's model; effects: {}",
                 pass, slam.size(), iteration.scan_residuals.rms_m, iteration.scan_residuals.matched,
                 iteration.scan_residuals.beams, iteration.scan_residuals_fitted.rms_m, names.empty() ? "none" : names);
    report.iterations.push_back(iteration);
    return result;
  };

  if (!request.reference_path.empty()) {
    io::TumReadResult tum = io::readTum(request.reference_path);
    if (tum.trajectory.size() < 2) throw std::runtime_error(request.reference_path + ": fewer than two poses");
    report.reference_given = true;
    report.stop_reason = "reference given";
    report.final = analyse(0, tum.trajectory, tum.trajectory, input.data.scans);
    report.converged = false;
    return report;
  }

  if (!input.data.ground_truth.empty()) {
    // The stack as it ran: the declared model and the scans as stamped, for the baseline.
    const std::string prefix = (fs::path(request.work_dir) / "declared").string();
    RewriteRequest rewrite = rewriteRequest(request.log_path, prefix + ".lcmlog", mapper.process,
                                            calib::deadReckoning({}, input.data.wheels, {}, odometry.track_width_m), 0.0);
    rewriteLog(rewrite);
    const io::Trajectory slam = runMapper({request.mapper_executable, mapper_config, rewrite.output, prefix});
    if (!request.keep_work) fs::remove(rewrite.output);
    report.declared_slam_truth = calib::truthMetrics(slam, input.data.ground_truth);
  }
  calib::ModelState model;
  std::vector<std::vector<std::string>> seen{{}};  // the effect sets each pass started from
  report.stop_reason = "pass limit";
  for (int pass = 0; pass < config.max_passes; ++pass) {
    size_t k = 0;
    Pose2 T_base_laser_used = declared.T_base_laser;
    if (const auto* mount = findEffect<calib::LidarMountEffect>(model, &k)) {
      T_base_laser_used = mount->trueMount(model.parameters[k].data());
    }
    const double time_offset_s = findEffect<calib::TimeOffsetEffect>(model, &k) ? model.parameters[k][0] : 0.0;
    // The range calibration found so far goes into the scans SLAM sees; its world is then
    // the true one, and the reference is scaled back to the declared ranges' world below.
    const double range_scale = findEffect<calib::RangeScaleEffect>(model, &k) ? model.parameters[k][0] : 1.0;
    const double range_bias_m = findEffect<calib::RangeBiasEffect>(model, &k) ? model.parameters[k][0] : 0.0;

    const std::string prefix = (fs::path(request.work_dir) / ("pass" + std::to_string(pass))).string();
    // Scans restamped at the odometry time of their mid-sweep: the mapper takes its
    // odometry prior at the scan stamp, and a prior from another time pulls the
    // reference towards the odometry it is meant to check.
    const double scan_shift_s = input.scan_time_shift_s - time_offset_s;
    RewriteRequest rewrite = rewriteRequest(
        request.log_path, prefix + ".lcmlog", mapper.process,
        calib::deadReckoning(model, input.data.wheels, positions, odometry.track_width_m), scan_shift_s);
    // De-skewed sweeps: SLAM's pose of a sweep is then the pose at the stamp
    // (calib/deskew.h); the scan-to-map residuals use the same sweeps.
    std::vector<LaserScan> deskewed;
    if (config.deskew_scans) {
      rewrite.deskew = true;
      rewrite.mid_sweep_s = input.scan_time_shift_s;
      rewrite.T_base_laser = T_base_laser_used;
      rewrite.deskewed_scans = &deskewed;
    }
    rewrite.range_scale = range_scale;
    rewrite.range_bias_m = range_bias_m;
    rewriteLog(rewrite);
    if (rewrite.deskew_failures > 0) {
      spdlog::info("calibrate: pass {}: {} scans outside the odometry left as recorded", pass, rewrite.deskew_failures);
    }
    writeMapperConfig(prefix + "_mapper.yaml", mapper_config,
                      {T_base_laser_used.x(), T_base_laser_used.y(), T_base_laser_used.yaw()});
    const io::Trajectory slam =
        runMapper({request.mapper_executable, prefix + "_mapper.yaml", rewrite.output, prefix});
    if (!request.keep_work) fs::remove(rewrite.output);

    // The reference in the declared base frame and at the original scan stamps, so that
    // every pass measures the effects against the declared model (and in the world the
    // declared ranges make).
    const Pose2 T_used_declared = T_base_laser_used * declared.T_base_laser.inverse();
    io::Trajectory reference;
    for (const auto& p : slam) {
      const Pose2 T = p.pose * T_used_declared;
      reference.push_back({p.utime - secondsToUtime(scan_shift_s), Pose2(range_scale * T.x(), range_scale * T.y(), T.yaw())});
    }
    calib::CalibrationResult result = analyse(pass, slam, reference, config.deskew_scans ? deskewed : input.data.scans);

    report.converged = settled(model, result);
    model = result.final_model;
    report.final = std::move(result);
    if (report.converged) {
      report.stop_reason = "settled";
      break;
    }
    // SLAM rerun with an effect makes it vanish, and without it makes it come back:
    // the reference cannot decide, so stop rather than go round.
    const bool changed = sortedNames(model) != seen.back();
    if (changed && std::find(seen.begin(), seen.end(), sortedNames(model)) != seen.end() && pass + 1 < config.max_passes) {
      report.stop_reason = "oscillating";
      break;
    }
    seen.push_back(sortedNames(model));
  }
  return report;
}

}  // namespace cairn::calibrate
