#include "calibration_loop.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <spdlog/spdlog.h>

#include "calib/scan_effects.h"
#include "calib/sensor_effects.h"
#include "calib/sweep_profile.h"
#include "calib/wheel_effects.h"
#include "calibration_session.h"
#include "io/tum.h"

namespace cairn::calibrate {
namespace {

// Passes after a sweep profile changed the model (at most; they stop when one settles).
constexpr int kPassesAfterSweepProfile = 2;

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

calib::ModelState withoutEffect(const calib::ModelState& model, const std::string& name) {
  calib::ModelState out;
  for (size_t k = 0; k < model.effects.size(); ++k) {
    if (model.effects[k]->name() == name) continue;
    out.effects.push_back(model.effects[k]);
    out.parameters.push_back(model.parameters[k]);
  }
  return out;
}

// The sweep profiled with SLAM in the loop (calib/sweep_profile.h): SLAM with `base` and
// each trial sweep, the scans read with it scored at that run's poses against their map,
// split into fitting and held-out part at `split` (on the log's clock).
calib::SweepProfileReport profileSweep(const Session& session, LogInput& input, const calib::ModelState& base,
                                       const std::vector<Eigen::Vector2d>& positions, Utime split) {
  const calib::CalibrationOptions& options = session.config().calibration;
  const calib::DeclaredModel& declared = session.declared();
  const double period = calib::scanPeriod(input.data.scans);
  size_t k = 0;
  const double bias_m = base.find<calib::RangeBiasEffect>(&k) ? -base.parameters[k][0] : 0.0;
  calib::SweepProfile profile(period, options.selection.scan_block_s, options.scan_residuals.max_residual_m);
  while (const std::optional<double> sweep_s = profile.next()) {
    calib::ModelState model = base;
    if (*sweep_s != 0.0) {
      model.effects.push_back(calib::makeEffect("lidar_sweep", declared));
      model.parameters.push_back({*sweep_s});
    }
    const SlamRun run = session.slamWith(model, positions, "sweep" + std::to_string(profile.trials().size()));
    input.data.reference = run.reference;
    const calib::PreparedData data = calib::prepare(input.data, input.scan_time_shift_s, &run.scans);
    if (data.reference.size() < 2) break;
    const calib::Predictor predictor(data.wheels, calib::positionsAt(data.reference, data.wheels),
                                     declared.odometry.track_width_m, &data.gyro);
    const std::vector<Eigen::Vector3d> twists =
        calib::scanTwists(base, predictor, run.scans, data.epoch, data.scan_time_shift_s, period);
    const double at = utimeToSeconds(split - data.epoch);
    const double t0 = data.reference.front().t_s - 1.0, t1 = data.reference.back().t_s + 1.0;
    calib::ScanModel scan_model;
    scan_model.bias_m = bias_m;
    scan_model.sweep_s = *sweep_s;
    profile.add(calib::sweepTrial(
        *sweep_s, calib::scanToMapResiduals(run.scans, data.reference, data.epoch, data.scan_time_shift_s,
                                            declared.T_base_laser, scan_model, {{t0, at}, {at, t1}},
                                            options.scan_residuals, &twists),
        data.epoch));
    spdlog::info("calibrate: sweep profile: {:.1f} ms, fitting part's scan cost {:.4f} m2 (no sweep: {:.4f}), "
                 "blocks' mean log ratio {:.3f}",
                 1e3 * *sweep_s, profile.trials().back().fit_cost, profile.trials().front().fit_cost,
                 profile.trials().back().fit_score);
  }
  calib::SweepProfileReport out;
  for (const auto& t : profile.trials()) {
    out.trials.push_back(
        {t.sweep_s, t.fit_cost, t.heldout_cost, t.fit_score, profile.blocks(t, false), profile.blocks(t, true)});
  }
  const calib::ProfiledSweep fit = profile.result();
  calib::CandidateScore& score = out.score;
  score.name = "lidar_sweep";
  score.delta_bic = std::numeric_limits<double>::quiet_NaN();
  score.fit_z = fit.valid ? fit.fit_z : 0.0;
  score.heldout_improvement = fit.heldout.improvement;
  score.heldout_z = fit.heldout.t;
  score.heldout_windows = fit.heldout.blocks;
  calib::judgeCandidate(&score, options.selection);
  score.verdict = "profiled with SLAM on de-swept scans: " + score.verdict;
  score.parameter_names = {"sweep_s"};
  score.parameters = {fit.value};
  score.stddev = {fit.stddev};
  return out;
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
                     const std::vector<LaserScan>& scans, const calib::CandidateScore* profiled_sweep = nullptr) {
    input.data.reference = reference;
    calib::PreparedData prepared = calib::prepare(input.data, input.scan_time_shift_s, &scans);
    prepared.profiled_sweep = profiled_sweep;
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

  // The sweep of scans without beam times, judged with SLAM in the loop: held at the poses
  // of SLAM on the bent scans (as the passes fit it), most of it is absorbed by them. When
  // the profile takes a sweep (or drops one the passes took), the passes go on with its
  // verdict in place of the fit at fixed poses, so the other effects are refitted on SLAM of
  // de-swept scans (a sweep left out biases the time offset).
  const auto& selection = config.calibration.selection;
  if (selection.sweep_slam_profile && !input.has_beam_times && calib::scanPeriod(input.data.scans) > 0 &&
      std::find(selection.candidates.begin(), selection.candidates.end(), "lidar_sweep") != selection.candidates.end() &&
      !input.data.reference.empty()) {
    const Utime split = input.data.reference.front().utime + secondsToUtime(report.final.split_s);
    const bool had_sweep = model.has("lidar_sweep");
    calib::ModelState base = withoutEffect(model, "lidar_sweep");
    report.sweep_profile = profileSweep(session, input, base, positions, split);
    const calib::CandidateScore& profiled = report.sweep_profile->score;
    spdlog::info("calibrate: sweep profile: {:.1f} ms, {}", 1e3 * profiled.parameters[0], profiled.verdict);
    if (profiled.accepted || had_sweep) {
      if (profiled.accepted) {
        base.effects.push_back(calib::makeEffect("lidar_sweep", declared));
        base.parameters.push_back(profiled.parameters);
      }
      model = base;
      report.stop_reason = "pass limit after the sweep profile";
      const int first = static_cast<int>(report.iterations.size());
      for (int pass = first; pass < first + kPassesAfterSweepProfile; ++pass) {
        const SlamRun run = session.slamWith(model, positions, "pass" + std::to_string(pass));
        calib::CalibrationResult result = analyse(pass, run.slam, run.reference, run.scans, &profiled);
        report.converged = settled(model, result);
        model = result.final_model;
        report.final = std::move(result);
        if (report.converged) {
          report.stop_reason = "settled after the sweep profile";
          break;
        }
      }
    }
  }
  return report;
}

}  // namespace cairn::calibrate
