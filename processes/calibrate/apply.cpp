#include "apply.h"

#include <spdlog/spdlog.h>

#include "calib/patch.h"
#include "calib/scan_effects.h"
#include "calib/sensor_effects.h"
#include "calibration_session.h"

namespace cairn::calibrate {
namespace {

// How the model reads the scans: its range bias and sweep (the range scale is in the
// reference's world already).
calib::ScanModel scanModelOf(const calib::ModelState& model) {
  calib::ScanModel out;
  for (size_t k = 0; k < model.effects.size(); ++k) {
    if (model.effects[k]->name() == "range_bias") out.bias_m = -model.parameters[k][0];
    if (model.effects[k]->name() == "lidar_sweep") out.sweep_s = model.parameters[k][0];
  }
  return out;
}

calib::ModelState wheelEffects(const calib::ModelState& model) {
  calib::ModelState out;
  for (size_t k = 0; k < model.effects.size(); ++k) {
    const std::string name = model.effects[k]->name();
    if (name != "wheel_radii" && name != "track_width") continue;
    out.effects.push_back(model.effects[k]);
    out.parameters.push_back(model.parameters[k]);
  }
  return out;
}

}  // namespace

calib::TransferReport runApply(const LoopRequest& request, const std::string& patch_path) {
  Session session(request.log_path, request.config_dir, request.work_dir, request.mapper_executable,
                  request.keep_work);
  const calib::DeclaredModel& declared = session.declared();
  const auto& options = session.config().calibration;
  LogInput& input = session.input();
  const calib::PatchModel patch = calib::modelFromPatch(calib::readPatch(patch_path), declared);
  for (const auto& key : patch.ignored) spdlog::warn("calibrate: --apply: {}: no effect reads it; ignored", key);

  calib::TransferReport report;
  report.log_path = request.log_path;
  report.config_dir = request.config_dir;
  report.patch_path = patch_path;
  report.ignored = patch.ignored;
  report.patch = calib::describeModel(patch.model, {});

  auto prepared = [&](const SlamRun& run) {
    input.data.reference = run.reference;
    return calib::prepare(input.data, input.scan_time_shift_s, &run.scans);
  };
  const SlamRun declared_run = session.slamWith({}, {}, "declared_model");
  const calib::PreparedData on_declared = prepared(declared_run);
  const SlamRun patched_run =
      session.slamWith(patch.model, calib::positionsAt(on_declared.reference, on_declared.wheels), "patched_model");
  const calib::PreparedData on_patched = prepared(patched_run);

  const calib::ModelState none;
  report.declared_on_patched = calib::transferFigures(none, on_patched, declared, options.windows);
  report.patched_on_patched = calib::transferFigures(patch.model, on_patched, declared, options.windows);
  report.declared_on_declared = calib::transferFigures(none, on_declared, declared, options.windows);
  report.patched_on_declared = calib::transferFigures(patch.model, on_declared, declared, options.windows);
  report.refitted = calib::refitPatch(patch.model, on_patched, declared, options.windows);

  // Each run's scans against its own map, read as its model says.
  auto scanFigures = [&](const calib::ModelState& model, const calib::PreparedData& data) {
    const calib::Predictor predictor(data.wheels, calib::positionsAt(data.reference, data.wheels),
                                     declared.odometry.track_width_m, &data.gyro);
    const std::vector<Eigen::Vector3d> twists = calib::scanTwists(model, predictor, *data.scans, data.epoch,
                                                                  data.scan_time_shift_s, calib::scanPeriod(*data.scans));
    const double t0 = data.reference.front().t_s - 1.0, t1 = data.reference.back().t_s + 1.0;
    return calib::scanToMapResiduals(*data.scans, data.reference, data.epoch, data.scan_time_shift_s,
                                     declared.T_base_laser, scanModelOf(model), t0, t1, options.scan_residuals, &twists);
  };
  if (!on_declared.reference.empty()) report.scans_declared = scanFigures(none, on_declared);
  if (!on_patched.reference.empty()) report.scans_patched = scanFigures(patch.model, on_patched);

  if (!input.data.ground_truth.empty()) {
    report.ground_truth = true;
    report.slam_declared_truth = calib::truthMetrics(declared_run.slam, input.data.ground_truth);
    report.slam_patched_truth = calib::truthMetrics(patched_run.slam, input.data.ground_truth);
    input.data.reference = input.data.ground_truth;
    const calib::PreparedData on_truth = calib::prepare(input.data, 0.0);
    report.declared_on_truth = calib::transferFigures(none, on_truth, declared, options.windows);
    report.patched_on_truth = calib::transferFigures(wheelEffects(patch.model), on_truth, declared, options.windows);
  }
  return report;
}

}  // namespace cairn::calibrate
