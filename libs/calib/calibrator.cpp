#include "calib/calibrator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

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

void judgeCandidate(CandidateScore* s, const SelectionOptions& options) {
  s->accepted = false;
  char text[160];
  if (!(s->delta_bic < -options.bic_margin)) {
    std::snprintf(text, sizeof(text), "rejected: BIC not lower by %.0f", options.bic_margin);
  } else if (!(s->heldout_improvement > options.min_heldout_improvement)) {
    std::snprintf(text, sizeof(text), "rejected: held-out residual squares %+.1f%% (needs %+.1f%%)",
                  -100.0 * s->heldout_improvement, -100.0 * options.min_heldout_improvement);
  } else {
    s->accepted = true;
    std::snprintf(text, sizeof(text), "significant");
  }
  s->verdict = text;
}

namespace {

// Mean of with - without over the windows, in standard errors of that mean.
double pairedZ(const std::vector<Eigen::Vector2d>& with, const std::vector<Eigen::Vector2d>& without, int c) {
  const double n = static_cast<double>(with.size());
  if (n < 3) return 0.0;
  double sum = 0.0, sum2 = 0.0;
  for (size_t i = 0; i < with.size(); ++i) {
    const double d = with[i][c] - without[i][c];
    sum += d;
    sum2 += d * d;
  }
  const double mean = sum / n, variance = std::max(sum2 / n - mean * mean, 0.0) * n / (n - 1.0);
  return variance > 0 ? mean / std::sqrt(variance / n) : 0.0;
}

}  // namespace

std::optional<DroppedEffect> effectToDrop(const ModelState& model, const Predictor& predictor,
                                          const std::vector<Window>& train, const std::vector<Window>& eval_test,
                                          const SelectionOptions& options) {
  std::vector<Eigen::Vector2d> with_squares;
  const ErrorFigures with = errorFigures(model, predictor, eval_test, &with_squares);
  if (with.windows == 0) return std::nullopt;
  std::optional<DroppedEffect> worst;
  double worst_z = options.heldout_worsening_z;
  for (size_t k = 0; k < model.effects.size(); ++k) {
    ModelState reduced;
    for (size_t j = 0; j < model.effects.size(); ++j) {
      if (j == k) continue;
      reduced.effects.push_back(model.effects[j]);
      reduced.parameters.push_back(model.effects[j]->identity());
    }
    const ModelState refit = reduced.effects.empty() ? reduced : fitModel(reduced, predictor, train).model;
    std::vector<Eigen::Vector2d> without_squares;
    const ErrorFigures without = errorFigures(refit, predictor, eval_test, &without_squares);
    if (without.translation_rmse_m <= 0 || without.heading_rmse_deg <= 0) continue;
    DroppedEffect d;
    d.name = model.effects[k]->name();
    d.translation_change = with.translation_rmse_m / without.translation_rmse_m - 1.0;
    d.heading_change = with.heading_rmse_deg / without.heading_rmse_deg - 1.0;
    d.translation_z = pairedZ(with_squares, without_squares, 0);
    d.heading_z = pairedZ(with_squares, without_squares, 1);
    const bool translation_worse =
        d.translation_change > options.max_heldout_worsening && d.translation_z > options.heldout_worsening_z;
    const bool heading_worse = d.heading_change > options.max_heldout_worsening && d.heading_z > options.heldout_worsening_z;
    const double z = std::max(translation_worse ? d.translation_z : 0.0, heading_worse ? d.heading_z : 0.0);
    if (z <= worst_z) continue;
    char text[240];
    std::snprintf(text, sizeof(text),
                  "dropped: with it the held-out translation RMSE is %+.1f%% (%+.1f standard errors) and the heading "
                  "RMSE %+.1f%% (%+.1f) against the model without it",
                  100.0 * d.translation_change, d.translation_z, 100.0 * d.heading_change, d.heading_z);
    d.verdict = text;
    worst = d;
    worst_z = z;
  }
  return worst;
}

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

ErrorFigures errorFigures(const ModelState& model, const Predictor& predictor, const std::vector<Window>& windows,
                          std::vector<Eigen::Vector2d>* squares) {
  ErrorFigures f;
  if (squares != nullptr) squares->clear();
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
    if (squares != nullptr) {
      squares->emplace_back((w.reference.translation() - predicted.translation()).squaredNorm(), h * h);
    }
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

namespace {

// A window's motion and residual in wheel-travel units: x, y and the heading change times
// half the track width (what each wheel rolled for it).
Eigen::Vector3d wheelUnits(const Pose2& T, double half_track_m) { return {T.x(), T.y(), T.yaw() * half_track_m}; }
Eigen::Vector3d wheelUnits(const Eigen::Vector3d& r, double half_track_m) { return {r.x(), r.y(), r.z() * half_track_m}; }

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

std::optional<Eigen::Vector4d> proposeSlipRegion(const ModelState& model, const Predictor& predictor,
                                                 const std::vector<Window>& windows, const SelectionOptions& options) {
  // Inside a slip region SLAM sees (1 - s) of the predicted motion, turns included: per
  // window, the residual against the prediction in wheel-travel units gives s by least
  // squares (s = -<r, P> / |P|^2 with information |P|^2 / sigma^2).
  const double half_track = 0.5 * predictor.declaredTrackWidth();
  const std::vector<WindowResidual> residuals = computeResiduals(model, predictor, windows);
  const auto p = model.pointers();
  struct Sample {
    Eigen::Vector2d where;
    double r_dot_p, p_dot_p;
  };
  std::vector<Sample> samples;
  std::vector<double> components;
  for (size_t i = 0; i < windows.size(); ++i) {
    const Eigen::Vector3d P = wheelUnits(predictor.slamIncrement(model.effects, p, windows[i].t0_s, windows[i].t1_s), half_track);
    const Eigen::Vector3d r = wheelUnits(residuals[i].odometry, half_track);
    for (int c = 0; c < 3; ++c) components.push_back(std::abs(r[c]));
    if (P.norm() < 0.1) continue;  // too little motion to say anything
    samples.push_back({windows[i].T_map_base0 * (0.5 * windows[i].reference.translation()), r.dot(P), P.squaredNorm()});
  }
  if (samples.size() < 20) return std::nullopt;
  const double sigma = std::max(1.4826 * median(components), 1e-4);  // robust residual scale per component
  struct Cell {
    double r_dot_p = 0.0, p_dot_p = 0.0;
    int n = 0;
    double z() const { return p_dot_p > 0 ? -r_dot_p / std::sqrt(p_dot_p) : 0.0; }  // slip estimate / its stddev * sigma
  };
  std::map<std::pair<long, long>, Cell> cells;
  const double size = options.slip_cell_m;
  for (const Sample& s : samples) {
    Cell& c = cells[{std::lround(std::floor(s.where.x() / size)), std::lround(std::floor(s.where.y() / size))}];
    c.r_dot_p += s.r_dot_p;
    c.p_dot_p += s.p_dot_p;
    ++c.n;
  }
  auto z = [&](const Cell& c) { return c.z() / sigma; };
  auto seed = cells.end();
  for (auto it = cells.begin(); it != cells.end(); ++it) {
    if (it->second.n >= 2 && (seed == cells.end() || std::abs(z(it->second)) > std::abs(z(seed->second)))) seed = it;
  }
  if (seed == cells.end() || std::abs(z(seed->second)) < options.slip_min_z) return std::nullopt;
  const double sign = z(seed->second) > 0 ? 1.0 : -1.0;
  std::set<std::pair<long, long>> region{seed->first};
  std::vector<std::pair<long, long>> frontier{seed->first};
  while (!frontier.empty()) {
    const auto c = frontier.back();
    frontier.pop_back();
    for (long dx = -1; dx <= 1; ++dx) {
      for (long dy = -1; dy <= 1; ++dy) {
        const std::pair<long, long> k{c.first + dx, c.second + dy};
        const auto it = cells.find(k);
        if (it == cells.end() || region.count(k)) continue;
        if (sign * z(it->second) < 0.5 * options.slip_min_z) continue;
        region.insert(k);
        frontier.push_back(k);
      }
    }
  }
  Eigen::Vector4d box(1e18, 1e18, -1e18, -1e18);
  for (const auto& [ix, iy] : region) {
    box[0] = std::min(box[0], static_cast<double>(ix) * size);
    box[1] = std::min(box[1], static_cast<double>(iy) * size);
    box[2] = std::max(box[2], static_cast<double>(ix + 1) * size);
    box[3] = std::max(box[3], static_cast<double>(iy + 1) * size);
  }
  // The cells give the box to a cell; each edge then moves (in eighths of a cell, up to
  // a cell either way) to where the fitted slip explains the windows best.
  const DeclaredModel declared;  // the slip effect reads nothing declared
  auto cost = [&](const Eigen::Vector4d& b) {
    if (b[2] - b[0] < 0.5 * size || b[3] - b[1] < 0.5 * size) return std::numeric_limits<double>::infinity();
    ModelState candidate = model;
    candidate.add(std::make_shared<RegionSlipEffect>(declared, b));
    const FitResult fit = fitModel(candidate, predictor, windows);
    return -2.0 * profileLogLikelihood(summarize(computeResiduals(fit.model, predictor, windows)));
  };
  double best = cost(box);
  for (int sweep = 0; sweep < 2; ++sweep) {
    bool moved = false;
    for (int edge = 0; edge < 4; ++edge) {
      const double start = box[edge];
      double best_value = start;
      for (int step = -8; step <= 8; ++step) {
        if (step == 0) continue;
        Eigen::Vector4d trial = box;
        trial[edge] = start + step * size / 8.0;
        const double c = cost(trial);
        if (c < best - 1e-9) {
          best = c;
          best_value = trial[edge];
        }
      }
      moved = moved || best_value != start;
      box[edge] = best_value;
    }
    if (!moved) break;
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
    const ErrorFigures base_figures = errorFigures(current.model, predictor, eval_test);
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
      CandidateScore score;
      score.name = name;
      score.delta_bic = bic(fit.model, predictor, train) - base_bic;
      const double test_squares =
          weightedSquares(summarize(computeResiduals(fit.model, predictor, test)), current.sigma);
      score.heldout_improvement = base_test > 0 ? 1.0 - test_squares / base_test : 0.0;
      const ErrorFigures figures = errorFigures(fit.model, predictor, eval_test);
      if (figures.windows > 0 && base_figures.translation_rmse_m > 0 && base_figures.heading_rmse_deg > 0) {
        score.heldout_translation_change = figures.translation_rmse_m / base_figures.translation_rmse_m - 1.0;
        score.heldout_heading_change = figures.heading_rmse_deg / base_figures.heading_rmse_deg - 1.0;
      }
      judgeCandidate(&score, options.selection);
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

  // Backward: an effect that makes a held-out error figure worse (in the company of the
  // others) is dropped, the rest refitted, until every effect earns its place.
  while (auto drop = effectToDrop(current.model, predictor, train, eval_test, options.selection)) {
    ModelState reduced;
    for (size_t k = 0; k < current.model.effects.size(); ++k) {
      if (current.model.effects[k]->name() == drop->name) continue;
      reduced.effects.push_back(current.model.effects[k]);
      reduced.parameters.push_back(current.model.effects[k]->identity());
    }
    current = fitOrKeep(reduced, predictor, train);
    result.dropped.push_back(*drop);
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
      CandidateScore score;
      score.name = "range_bias";
      score.delta_bic = fit.delta_bic;
      score.heldout_improvement = fit.heldout_improvement;
      judgeCandidate(&score, options.selection);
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
