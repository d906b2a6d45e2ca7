#include "calib/calibrator.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <limits>

#include "calib/wheel_effects.h"
#include "core/angles.h"

namespace cairn::calib {
namespace {

int parameterCount(const ModelState& model) {
  int k = 0;
  for (const auto& p : model.parameters) k += static_cast<int>(p.size());
  return k;
}

double bic(const ModelState& model, const Predictor& predictor, const std::vector<Window>& windows) {
  const ResidualSummary s = summarize(computeResiduals(model, predictor, windows));
  return -2.0 * profileLogLikelihood(s) + parameterCount(model) * std::log(std::max(s.total(), 1));
}

FitResult fitOrKeep(const ModelState& model, const Predictor& predictor, const std::vector<Window>& windows) {
  if (!model.effects.empty()) return fitModel(model, predictor, windows);
  FitResult result;
  result.model = model;
  result.converged = true;
  const ResidualSummary s = summarize(computeResiduals(model, predictor, windows));
  for (int c = 0; c < kNumComponents; ++c) result.sigma[c] = std::max(s.rms(c), 1e-4);
  return result;
}

std::vector<double> effectStddev(const Eigen::MatrixXd& covariance, size_t n) {
  std::vector<double> out(n, std::numeric_limits<double>::quiet_NaN());
  if (covariance.rows() != static_cast<long>(n)) return out;
  for (size_t i = 0; i < n; ++i) out[i] = std::sqrt(std::max(covariance(static_cast<long>(i), static_cast<long>(i)), 0.0));
  return out;
}

// The reported values of an effect and their standard deviations by linear propagation.
EffectEstimate describe(const Effect& effect, const std::vector<double>& p, const Eigen::MatrixXd& covariance) {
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

}  // namespace

std::map<std::string, double> ErrorFigures::asMap() const {
  return {{"windows", windows},
          {"odometry_translation_rmse_m", translation_rmse_m},
          {"odometry_translation_per_path_percent", translation_per_path_percent},
          {"odometry_heading_rmse_deg", heading_rmse_deg},
          {"gyro_heading_rmse_deg", gyro_heading_rmse_deg}};
}

PreparedData prepare(const CalibData& data, double scan_time_shift_s, const std::vector<LaserScan>* scans) {
  const Utime epoch = data.reference.empty() ? 0 : data.reference.front().utime;
  return PreparedData{epoch, WheelTrack(data.wheels, epoch), GyroTrack(data.gyro, epoch),
                      relativeTimes(data.reference, epoch, scan_time_shift_s), scans, scan_time_shift_s};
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
    const double e = (w.reference.translation() - predicted.translation()).norm();
    t2 += e * e;
    if (w.path_m > 0) rel2 += (e / w.path_m) * (e / w.path_m);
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
  const double n = static_cast<double>(windows.size());
  f.translation_rmse_m = std::sqrt(t2 / n);
  f.translation_per_path_percent = 100.0 * std::sqrt(rel2 / n);
  f.heading_rmse_deg = radToDeg(std::sqrt(h2 / n));
  if (gyro_count > 0) f.gyro_heading_rmse_deg = radToDeg(std::sqrt(g2 / gyro_count));
  return f;
}

std::optional<Eigen::Vector4d> proposeSlipRegion(const ModelState& model, const Predictor& predictor,
                                                 const std::vector<Window>& windows, const SelectionOptions& options) {
  // Forward residual per metre of reference path, at the window's middle.
  std::vector<double> ratio;
  std::vector<Eigen::Vector2d> where;
  const std::vector<WindowResidual> residuals = computeResiduals(model, predictor, windows);
  for (size_t i = 0; i < windows.size(); ++i) {
    if (windows[i].path_m < 0.2) continue;
    ratio.push_back(residuals[i].odometry.x() / windows[i].path_m);
    where.push_back(windows[i].T_map_base0 * (0.5 * windows[i].reference.translation()));
  }
  if (ratio.size() < 20) return std::nullopt;
  std::vector<double> sorted = ratio;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
  const double median = sorted[sorted.size() / 2];
  std::vector<double> deviation(ratio.size());
  for (size_t i = 0; i < ratio.size(); ++i) deviation[i] = std::abs(ratio[i] - median);
  sorted = deviation;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
  const double sigma = std::max(1.4826 * sorted[sorted.size() / 2], 1e-6);  // robust spread
  struct Cell {
    double sum = 0.0;
    int n = 0;
    double z() const { return n > 0 ? sum / n / (1.0 / std::sqrt(n)) : 0.0; }
  };
  std::map<std::pair<long, long>, Cell> cells;
  const double size = options.slip_cell_m;
  for (size_t i = 0; i < ratio.size(); ++i) {
    Cell& c = cells[{std::lround(std::floor(where[i].x() / size)), std::lround(std::floor(where[i].y() / size))}];
    c.sum += (ratio[i] - median) / sigma;
    ++c.n;
  }
  auto seed = cells.end();
  for (auto it = cells.begin(); it != cells.end(); ++it) {
    if (it->second.n >= 3 && (seed == cells.end() || std::abs(it->second.z()) > std::abs(seed->second.z()))) seed = it;
  }
  if (seed == cells.end() || std::abs(seed->second.z()) < options.slip_min_z) return std::nullopt;
  const double sign = seed->second.z() > 0 ? 1.0 : -1.0;
  std::set<std::pair<long, long>> region{seed->first};
  std::vector<std::pair<long, long>> frontier{seed->first};
  while (!frontier.empty()) {
    const auto c = frontier.back();
    frontier.pop_back();
    for (long dx = -1; dx <= 1; ++dx) {
      for (long dy = -1; dy <= 1; ++dy) {
        const std::pair<long, long> k{c.first + dx, c.second + dy};
        const auto it = cells.find(k);
        if (it == cells.end() || region.count(k) || it->second.n < 2) continue;
        if (sign * it->second.z() < 0.5 * options.slip_min_z) continue;
        region.insert(k);
        frontier.push_back(k);
      }
    }
  }
  Eigen::Vector4d box(1e18, 1e18, -1e18, -1e18);
  for (const auto& [ix, iy] : region) {
    box[0] = std::min(box[0], ix * size);
    box[1] = std::min(box[1], iy * size);
    box[2] = std::max(box[2], (ix + 1) * size);
    box[3] = std::max(box[3], (iy + 1) * size);
  }
  return box;
}

CalibrationResult calibrate(const PreparedData& data, const DeclaredModel& declared,
                            const CalibrationOptions& options) {
  CalibrationResult result;
  const Predictor predictor(data.wheels, positionsAt(data.reference, data.wheels), declared.odometry.track_width_m,
                            &data.gyro);
  const std::vector<Window> windows =
      makeWindows(data.reference, data.wheels, &data.gyro, options.windows, WindowKind::kDuration);
  const std::vector<Window> eval_windows =
      makeWindows(data.reference, data.wheels, &data.gyro, options.windows, WindowKind::kPathLength);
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

  FitResult current = fitOrKeep(ModelState{}, predictor, train);
  const ModelState declared_model;
  const auto& names = options.selection.candidates;
  if (std::find(names.begin(), names.end(), "region_slip") != names.end()) {
    result.slip_region = proposeSlipRegion(declared_model, predictor, train, options.selection);
  }
  for (;;) {
    SelectionRound round;
    round.model = current.model.names();
    const double base_bic = bic(current.model, predictor, train);
    const double base_test = weightedSquares(summarize(computeResiduals(current.model, predictor, test)), current.sigma);
    double best_bic = 0.0;
    FitResult best_fit;
    for (const std::string& name : options.selection.candidates) {
      if (current.model.has(name)) continue;
      ModelState candidate = current.model;
      if (name == "region_slip") {
        if (!result.slip_region) continue;
        candidate.add(std::make_shared<RegionSlipEffect>(declared, *result.slip_region));
      } else {
        candidate.add(makeEffect(name, declared));
      }
      if (candidate.effects.back()->scanOnly()) continue;
      if (name == "lidar_time_offset" && result.lag.valid) candidate.parameters.back()[0] = result.lag.lag_s;
      FitResult fit = fitModel(candidate, predictor, train);
      CandidateScore score{name, bic(fit.model, predictor, train) - base_bic, 0.0, false};
      const double test_squares =
          weightedSquares(summarize(computeResiduals(fit.model, predictor, test)), current.sigma);
      score.heldout_improvement = base_test > 0 ? 1.0 - test_squares / base_test : 0.0;
      score.accepted = score.delta_bic < -options.selection.bic_margin &&
                       score.heldout_improvement > options.selection.min_heldout_improvement;
      // Forward selection by BIC: of two explanations of one signal (a common wheel scale
      // and a range scale) the one with fewer parameters wins.
      if (score.accepted && (round.chosen.empty() || score.delta_bic < best_bic)) {
        best_bic = score.delta_bic;
        best_fit = fit;
        round.chosen = name;
      }
      round.scores.push_back(score);
    }
    result.rounds.push_back(round);
    if (round.chosen.empty()) break;
    current = best_fit;
  }

  result.before = errorFigures(declared_model, predictor, eval_test);
  result.after = errorFigures(current.model, predictor, eval_test);

  const FitResult final_fit = fitOrKeep(current.model, predictor, windows);
  result.final_model = final_fit.model;
  result.fit_summary = final_fit.summary;
  for (size_t k = 0; k < final_fit.model.effects.size(); ++k) {
    result.effects.push_back(describe(*final_fit.model.effects[k], final_fit.model.parameters[k],
                                      k < final_fit.covariance.size() ? final_fit.covariance[k] : Eigen::MatrixXd()));
  }
  // Scan-only effects: fitted and scored on the scan-to-map residuals.
  const auto& candidates = options.selection.candidates;
  const bool want_range_bias = std::find(candidates.begin(), candidates.end(), "range_bias") != candidates.end();
  if (want_range_bias && data.scans && !data.scans->empty()) {
    result.range_bias = fitRangeBias(*data.scans, data.reference, data.epoch, data.scan_time_shift_s,
                                     declared.T_base_laser, split, options.scan_residuals);
    const RangeBiasFit& fit = result.range_bias;
    if (fit.valid) {
      CandidateScore score{"range_bias", fit.delta_bic, fit.heldout_improvement, false};
      score.accepted = fit.delta_bic < -options.selection.bic_margin &&
                       fit.heldout_improvement > options.selection.min_heldout_improvement;
      SelectionRound round;
      round.model = current.model.names();
      round.scores.push_back(score);
      if (score.accepted) {
        round.chosen = "range_bias";
        std::shared_ptr<const Effect> effect = makeEffect("range_bias", declared);
        Eigen::MatrixXd covariance(1, 1);
        covariance(0, 0) = fit.stddev_m * fit.stddev_m;
        result.effects.push_back(describe(*effect, {fit.bias_m}, covariance));
        result.final_model.effects.push_back(effect);
        result.final_model.parameters.push_back({fit.bias_m});
      }
      result.rounds.push_back(round);
    }
  }

  result.residuals_before = computeResiduals(declared_model, predictor, windows);
  result.residuals_after = computeResiduals(result.final_model, predictor, windows);
  result.relations_before = relateToCauses(windows, result.residuals_before);
  result.relations_after = relateToCauses(windows, result.residuals_after);
  return result;
}

}  // namespace cairn::calib
