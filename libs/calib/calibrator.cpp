#include "calib/calibrator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "calib/observability.h"
#include "calib/selection.h"
#include "calib/sensor_effects.h"
#include "core/angles.h"
#include "core/options_check.h"

namespace cairn::calib {
namespace {

std::vector<double> effectStddev(const Eigen::MatrixXd& covariance, size_t n) {
  std::vector<double> out(n, std::numeric_limits<double>::quiet_NaN());
  if (covariance.rows() != static_cast<long>(n)) return out;
  for (size_t i = 0; i < n; ++i) out[i] = std::sqrt(std::max(covariance(static_cast<long>(i), static_cast<long>(i)), 0.0));
  return out;
}

}  // namespace

EffectEstimate describeEffect(const Effect& effect, const std::vector<double>& p, const Eigen::MatrixXd& covariance) {
  EffectEstimate e;
  e.name = effect.name();
  e.description = effect.description();
  e.parameter_names = effect.parameterNames();
  e.parameters = p;
  e.stddev = effectStddev(covariance, p.size());
  e.reported = effect.report(p.data());
  e.patch = effect.patch(p.data());
  const size_t m = e.reported.size(), n = p.size();
  e.reported_stddev.assign(m, std::numeric_limits<double>::quiet_NaN());
  if (covariance.rows() != static_cast<long>(n)) return e;
  Eigen::MatrixXd J(m, n);
  for (size_t j = 0; j < n; ++j) {
    std::vector<double> plus = p, minus = p;
    const double h = 1e-6 * std::max(1.0, std::abs(p[j]));
    plus[j] += h;
    minus[j] -= h;
    const auto rp = effect.report(plus.data()), rm = effect.report(minus.data());
    for (size_t i = 0; i < m; ++i) J(static_cast<long>(i), static_cast<long>(j)) = (rp[i].value - rm[i].value) / (2 * h);
  }
  const Eigen::MatrixXd C = J * covariance * J.transpose();
  for (size_t i = 0; i < m; ++i) e.reported_stddev[i] = std::sqrt(std::max(C(static_cast<long>(i), static_cast<long>(i)), 0.0));
  return e;
}

namespace {

bool wanted(const SelectionOptions& options, const std::string& name) {
  return std::find(options.candidates.begin(), options.candidates.end(), name) != options.candidates.end();
}

std::string fmt(const char* format, double v) {
  char text[64];
  std::snprintf(text, sizeof(text), format, v);
  return text;
}

// The scan-only effects (range bias; the sweep of scans without beam times), fitted on
// the scan-to-map residuals at the reference poses and judged like the odometry effects.
void fitScanEffects(const PreparedData& data, const DeclaredModel& declared, const CalibrationOptions& options,
                    const Predictor& predictor, double split, CalibrationResult* result) {
  const SelectionOptions& selection = options.selection;
  const std::vector<LaserScan>& scans = *data.scans;
  const double period = scanPeriod(scans);
  result->scan_twists = scanTwists(result->final_model, predictor, scans, data.epoch, data.scan_time_shift_s, period);
  const double t0 = data.reference.front().t_s - 1.0, t1 = data.reference.back().t_s + 1.0;
  auto evaluate = [&](const ScanModel& model) {
    return scanToMapResiduals(scans, data.reference, data.epoch, data.scan_time_shift_s, declared.T_base_laser, model,
                              {{t0, split}, {split, t1}}, options.scan_residuals, &result->scan_twists);
  };
  ScanModel model;
  SelectionRound round;
  round.model = result->final_model.names();
  // A judged candidate: recorded, and taken into the model when accepted.
  auto take = [&](const CandidateScore& score, double* value) {
    round.scores.push_back(score);
    if (!score.accepted) return;
    const double v = score.parameters[0], stddev = score.stddev[0];
    *value = v;
    round.chosen += (round.chosen.empty() ? "" : "+") + score.name;
    std::shared_ptr<const Effect> effect = makeEffect(score.name, declared);
    Eigen::MatrixXd covariance(1, 1);
    covariance(0, 0) = stddev * stddev;
    result->effects.push_back(describeEffect(*effect, {v}, std::isfinite(stddev) ? covariance : Eigen::MatrixXd()));
    result->final_model.effects.push_back(effect);
    result->final_model.parameters.push_back({v});
  };
  auto tryEffect = [&](const std::string& name, double lo, double hi, double* value) {
    const ScanModel base = model;
    const ScalarScanFit fit = fitScanScalar(
        [&](double v) {
          ScanModel m = base;
          *(name == "range_bias" ? &m.bias_m : &m.sweep_s) = name == "range_bias" ? -v : v;
          return evaluate(m);
        },
        lo, hi, 0.0, selection.scan_block_s, options.scan_residuals.max_residual_m);
    if (!fit.valid) return;
    CandidateScore score;
    score.name = name;
    score.delta_bic = std::numeric_limits<double>::quiet_NaN();
    score.fit_z = fit.fit_z;
    score.heldout_improvement = fit.heldout.improvement;
    score.heldout_z = fit.heldout.t;
    score.heldout_windows = fit.heldout.windows;
    judgeCandidate(&score, selection);
    score.parameter_names = makeEffect(name, declared)->parameterNames();
    score.parameters = {fit.value};
    score.stddev = {fit.stddev};
    take(score, value);
  };
  // The sweep first: a bent scan also looks like a bias on the walls it is bent against.
  // A sweep profiled with SLAM in the loop is taken as the profile judged it (the poses
  // here are SLAM's on scans de-swept by it: refitted at them, it would only confirm itself).
  if (data.profiled_sweep != nullptr) {
    take(*data.profiled_sweep, &model.sweep_s);
  } else if (wanted(selection, "lidar_sweep") && !data.scans_have_beam_times && period > 0) {
    tryEffect("lidar_sweep", -period, period, &model.sweep_s);
  }
  double bias = 0.0;
  if (wanted(selection, "range_bias")) {
    tryEffect("range_bias", -0.2, 0.2, &bias);
    model.bias_m = -bias;
  }
  if (!round.scores.empty()) result->rounds.push_back(round);
  result->scan_model = model;
  const ScanModel identity;
  result->scan_heldout_declared = evaluate(identity)[1];
  result->scan_heldout_fitted = evaluate(model)[1];
}

// Residual structure the final model leaves, and for each relation the library effect that
// would remove most of it if it were forced in.
std::vector<Lack> findLacks(const CalibrationResult& result, const Predictor& predictor,
                            const SelectionOptions& options, const DeclaredModel& declared) {
  std::vector<Lack> lacks = strongRelations(result.relations_after);
  if (lacks.size() > 3) lacks.resize(3);
  ModelState odometry;  // the final model without its scan-only effects
  for (size_t k = 0; k < result.final_model.effects.size(); ++k) {
    if (result.final_model.effects[k]->scanOnly()) continue;
    odometry.effects.push_back(result.final_model.effects[k]);
    odometry.parameters.push_back(result.final_model.parameters[k]);
  }
  for (Lack& lack : lacks) {
    double best = lack.relation.r2;
    for (const auto& name : options.candidates) {
      if (name == "region_slip" || odometry.has(name) || makeEffect(name, declared)->scanOnly()) continue;
      ModelState candidate = odometry;
      candidate.add(makeEffect(name, declared));
      const FitResult fit = fitModel(candidate, predictor, result.windows);
      for (const auto& r : relateToCauses(result.windows, computeResiduals(fit.model, predictor, result.windows))) {
        if (r.residual != lack.relation.residual || r.cause != lack.relation.cause) continue;
        if (r.r2 < best) {
          best = r.r2;
          lack.closest_effect = name;
          lack.r2_with_closest = r.r2;
        }
      }
    }
    if (lack.closest_effect.empty() || lack.r2_with_closest > 0.5 * lack.relation.r2) lack.closest_effect.clear();
    lack.text = "the " + lack.relation.residual + " residual still follows " + lack.relation.cause + " (R² " +
                fmt("%.2f", lack.relation.r2) + ", slope " + fmt("%.3g", lack.relation.slope) + ", " +
                fmt("%.1f", lack.t) + " standard errors over " + std::to_string(lack.relation.count) + " windows): ";
    if (lack.closest_effect.empty()) {
      lack.text += "no effect in the library explains it; the model lacks an effect that follows " + lack.relation.cause;
    } else {
      lack.text += lack.closest_effect + " would remove most of it (R² " + fmt("%.2f", lack.r2_with_closest) +
                   ") but did not pass the selection";
    }
  }
  return lacks;
}

}  // namespace

std::map<std::string, double> ErrorFigures::asMap() const {
  return {{"windows", windows},
          {"translation_windows", translation_windows},
          {"odometry_translation_rmse_m", translation_rmse_m},
          {"odometry_translation_per_path_percent", translation_per_path_percent},
          {"odometry_heading_rmse_deg", heading_rmse_deg},
          {"gyro_heading_rmse_deg", gyro_heading_rmse_deg}};
}

PreparedData prepare(const CalibData& data, double scan_time_shift_s, const std::vector<LaserScan>* scans) {
  const Utime epoch = data.reference.empty() ? 0 : data.reference.front().utime;
  bool beam_times = false;
  for (const LaserScan& scan : data.scans) {
    for (float t : scan.time_offset_s) beam_times = beam_times || t != 0.0f;
    if (beam_times) break;
  }
  return PreparedData{epoch,   WheelTrack(data.wheels, epoch), GyroTrack(data.gyro, epoch),
                      relativeTimes(data.reference, epoch, scan_time_shift_s), scans, scan_time_shift_s,
                      beam_times || data.scans.empty()};
}

ErrorFigures errorFigures(const ModelState& model, const Predictor& predictor, const std::vector<Window>& windows) {
  ErrorFigures f;
  double t2 = 0, rel2 = 0, h2 = 0, g2 = 0;
  int gyro_count = 0;
  const auto p = model.pointers();
  double scale = 1.0, bias = 0.0;
  for (size_t k = 0; k < model.effects.size(); ++k) model.effects[k]->gyro(p[k], &scale, &bias);
  for (const Window& w : windows) {
    const Pose2 predicted = predictor.slamIncrement(model.effects, p, w.t0_s, w.t1_s);
    if (w.translation_constrained) {
      const double e = (w.reference.translation() - predicted.translation()).norm();
      t2 += e * e;
      if (w.path_m > 0) rel2 += (e / w.path_m) * (e / w.path_m);
      ++f.translation_windows;
    }
    const double h = angleDiff(w.reference.yaw(), predicted.yaw());
    h2 += h * h;
    if (w.has_gyro) {
      const double g = (predictor.measuredGyro(model.effects, p, w.t0_s, w.t1_s) - bias * (w.t1_s - w.t0_s)) / scale - w.dyaw_rad;
      g2 += g * g;
      ++gyro_count;
    }
  }
  f.windows = static_cast<int>(windows.size());
  if (f.windows == 0) return f;
  if (f.translation_windows > 0) {
    f.translation_rmse_m = std::sqrt(t2 / f.translation_windows);
    f.translation_per_path_percent = 100.0 * std::sqrt(rel2 / f.translation_windows);
  }
  f.heading_rmse_deg = radToDeg(std::sqrt(h2 / f.windows));
  if (gyro_count > 0) f.gyro_heading_rmse_deg = radToDeg(std::sqrt(g2 / gyro_count));
  return f;
}

std::vector<Window> observedWindows(const PreparedData& data, const WindowOptions& options, WindowKind kind) {
  std::vector<Window> windows = makeWindows(data.reference, data.wheels, &data.gyro, options, kind);
  if (data.scans && !data.scans->empty()) {
    std::vector<double> times;
    for (const LaserScan& scan : *data.scans) times.push_back(utimeToSeconds(scan.utime - data.epoch) + data.scan_time_shift_s);
    markUnconstrainedTranslation(&windows, times, weakDirectionPoints(*data.scans), options.min_constraining_points,
                                 options.max_unconstrained_fraction);
  }
  return windows;
}

CalibrationResult calibrate(const PreparedData& data, const DeclaredModel& declared,
                            const CalibrationOptions& options) {
  options::check(options, "calibration options");  // options built in code are checked as a config is
  CalibrationResult result;
  const Predictor predictor(data.wheels, positionsAt(data.reference, data.wheels), declared.odometry.track_width_m,
                            &data.gyro);
  const std::vector<Window> windows = observedWindows(data, options.windows, WindowKind::kDuration);
  const std::vector<Window> eval_windows = observedWindows(data, options.windows, WindowKind::kPathLength);
  if (data.reference.size() < 2) return result;
  const double split = data.reference.front().t_s +
                       options.selection.train_fraction * (data.reference.back().t_s - data.reference.front().t_s);
  std::vector<Window> train, test, eval_test;
  for (const Window& w : windows) (w.t1_s <= split ? train : test).push_back(w);
  for (const Window& w : eval_windows) {
    if (w.t0_s >= split) eval_test.push_back(w);
  }
  result.num_fit_windows = static_cast<int>(train.size());
  result.num_test_windows = static_cast<int>(test.size());
  result.windows = windows;
  result.lag = yawRateLag(data.reference, data.wheels, declared.odometry.track_width_m);
  result.split_s = split;

  const SelectionContext context{predictor, train, test, eval_test, options.selection, declared, result.lag};
  auto seconds_since = [](std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  auto start = std::chrono::steady_clock::now();
  SelectionOutcome selected = selectEffects(context);
  result.rounds = std::move(selected.rounds);
  result.dropped = std::move(selected.dropped);
  result.slip_region = selected.slip_region;

  const ModelState declared_model;
  result.before = errorFigures(declared_model, predictor, eval_test);
  result.after = errorFigures(selected.fit.model, predictor, eval_test);

  const FitResult final_fit = fitOrKeep(selected.fit.model, predictor, windows);
  result.final_model = final_fit.model;
  result.fit_summary = final_fit.summary;
  for (size_t k = 0; k < final_fit.model.effects.size(); ++k) {
    result.effects.push_back(describeEffect(*final_fit.model.effects[k], final_fit.model.parameters[k],
                                      k < final_fit.covariance.size() ? final_fit.covariance[k] : Eigen::MatrixXd()));
  }
  result.selection_s = seconds_since(start);
  start = std::chrono::steady_clock::now();
  if (data.scans && !data.scans->empty()) fitScanEffects(data, declared, options, predictor, split, &result);
  result.scan_effects_s = seconds_since(start);
  start = std::chrono::steady_clock::now();

  result.residuals_before = computeResiduals(declared_model, predictor, windows);
  result.residuals_after = computeResiduals(result.final_model, predictor, windows);
  result.relations_before = relateToCauses(windows, result.residuals_before);
  result.relations_after = relateToCauses(windows, result.residuals_after);
  result.lacks = findLacks(result, predictor, options.selection, declared);
  result.diagnosis_s = seconds_since(start);
  return result;
}

}  // namespace cairn::calib
