#include "calibration_loop.h"

#include <algorithm>
#include <cmath>

#include <spdlog/spdlog.h>

#include "calib/sensor_effects.h"
#include "calib/wheel_effects.h"
#include "calibration_session.h"
#include "io/tum.h"

namespace cairn::calibrate {
namespace {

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
  const auto* slip_before = previous.find<calib::RegionSlipEffect>(&a);
  const auto* slip_now = result.final_model.find<calib::RegionSlipEffect>(&b);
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

}  // namespace

calib::LoopReport runLoop(const LoopRequest& request) {
  Session session(request.log_path, request.config_dir, request.work_dir, request.mapper_executable,
                  request.keep_work);
  const calib::DeclaredModel& declared = session.declared();
  const CalibrateConfig& config = session.config();
  LogInput& input = session.input();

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
    iteration.dropped = result.dropped;
    // Restamped scans: SLAM poses are stamped at their mid-sweep time on the odometry clock.
    iteration.slam_truth = calib::truthMetrics(slam, input.data.ground_truth);
    // The held-out part's scans at this pass's SLAM poses: ranges as logged, and read with
    // the scan-only effects this pass found.
    iteration.scan_residuals = result.scan_heldout_declared;
    iteration.scan_residuals_fitted = result.scan_heldout_fitted;
    std::string names;
    for (const auto& e : iteration.effects) {
      names += (names.empty() ? "" : "; ") + e.name;
      for (const auto& v : e.reported) names += " " + v.name + "=" + std::to_string(v.value);
    }
    spdlog::info("calibrate: pass {}: {} SLAM poses; held-out scan-to-map residual RMS {:.4f} m ({} of {} beams), "
                 "{:.4f} m with this pass's model; effects: {}; {:.1f} s selection, {:.1f} s scan effects, {:.1f} s "
                 "diagnosis",
                 pass, slam.size(), iteration.scan_residuals.rms_m, iteration.scan_residuals.matched,
                 iteration.scan_residuals.beams, iteration.scan_residuals_fitted.rms_m, names.empty() ? "none" : names,
                 result.selection_s, result.scan_effects_s, result.diagnosis_s);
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

  // The stack as it ran: the declared model and the scans as stamped, for the baseline.
  if (!input.data.ground_truth.empty()) {
    report.declared_slam_truth = calib::truthMetrics(session.slamAsRecorded(), input.data.ground_truth);
  }
  calib::ModelState model;
  std::vector<std::vector<std::string>> seen{{}};  // the effect sets each pass started from
  report.stop_reason = "pass limit";
  for (int pass = 0; pass < config.max_passes; ++pass) {
    const SlamRun run = session.slamWith(model, positions, "pass" + std::to_string(pass));
    calib::CalibrationResult result = analyse(pass, run.slam, run.reference, run.scans);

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
