#include "calib/selection.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "calib/heldout.h"
#include "calib/slip_region.h"
#include "calib/wheel_effects.h"

namespace cairn::calib {
namespace {

int parameterCount(const ModelState& model) {
  int k = 0;
  for (const auto& e : model.effects) k += e->freeParameters();
  return k;
}

ModelState without(const ModelState& model, const std::string& name) {
  ModelState out;
  for (size_t k = 0; k < model.effects.size(); ++k) {
    if (model.effects[k]->name() == name) continue;
    out.effects.push_back(model.effects[k]);
    out.parameters.push_back(model.parameters[k]);
  }
  return out;
}

bool scanOnlyName(const std::string& name) {
  return name != "region_slip" && makeEffect(name, DeclaredModel{})->scanOnly();
}

// Every candidate the rounds try: the single effects, then the coupled groups.
std::vector<std::string> candidateNames(const SelectionOptions& options) {
  std::vector<std::string> out;
  for (const auto& name : options.candidates) {
    if (!scanOnlyName(name)) out.push_back(name);
  }
  for (const auto& group : options.coupled) {
    std::string joined;
    bool all_candidates = !group.empty();
    for (const auto& name : group) {
      joined += (joined.empty() ? "" : "+") + name;
      all_candidates = all_candidates &&
                       std::find(options.candidates.begin(), options.candidates.end(), name) != options.candidates.end();
    }
    if (all_candidates && group.size() > 1) out.push_back(joined);
  }
  return out;
}

}  // namespace

std::vector<std::string> candidateEffects(const std::string& name) {
  std::vector<std::string> out;
  size_t start = 0;
  for (;;) {
    const size_t plus = name.find('+', start);
    out.push_back(name.substr(start, plus == std::string::npos ? std::string::npos : plus - start));
    if (plus == std::string::npos) return out;
    start = plus + 1;
  }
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
  result.sigma = residualScales(summarize(computeResiduals(model, predictor, windows)));
  return result;
}

void judgeCandidate(CandidateScore* s, const SelectionOptions& options) {
  s->accepted = false;
  char text[200];
  const bool scan_only = std::isnan(s->delta_bic);
  if (scan_only && !(s->fit_z > options.scan_fit_min_z)) {
    std::snprintf(text, sizeof(text), "rejected: the fitting part's scans improve by %.1f standard errors (needs %.1f)",
                  s->fit_z, options.scan_fit_min_z);
  } else if (!scan_only && !(s->delta_bic < -options.bic_margin)) {
    std::snprintf(text, sizeof(text), "rejected: BIC not lower by %.0f", options.bic_margin);
  } else if (!(s->heldout_z > options.heldout_min_z) || !(s->heldout_improvement > options.min_heldout_improvement)) {
    std::snprintf(text, sizeof(text),
                  "rejected: held-out %s it touches %+.1f%% (%.1f standard errors; needs %.1f and %+.1f%%)",
                  scan_only ? "scan blocks" : "windows", -100.0 * s->heldout_improvement, s->heldout_z,
                  options.heldout_min_z, -100.0 * options.min_heldout_improvement);
  } else {
    s->accepted = true;
    std::snprintf(text, sizeof(text), "significant");
  }
  s->verdict = text;
}

CandidateScore compareModels(const std::string& name, const ModelState& with, const FitResult& without_fit,
                             const SelectionContext& c) {
  CandidateScore score;
  score.name = name;
  score.delta_bic = bic(with, c.predictor, c.train) - bic(without_fit.model, c.predictor, c.train);
  const PairedComparison heldout = comparePaired(windowCosts(with, c.predictor, c.test, without_fit.sigma),
                                                 windowCosts(without_fit.model, c.predictor, c.test, without_fit.sigma));
  score.heldout_improvement = heldout.improvement;
  score.heldout_z = heldoutZ(heldout.gain, parameterCount(with) - parameterCount(without_fit.model));
  score.heldout_windows = heldout.windows;
  const ErrorFigures a = errorFigures(with, c.predictor, c.eval_test);
  const ErrorFigures b = errorFigures(without_fit.model, c.predictor, c.eval_test);
  if (a.windows > 0 && b.translation_rmse_m > 0 && b.heading_rmse_deg > 0) {
    score.heldout_translation_change = a.translation_rmse_m / b.translation_rmse_m - 1.0;
    score.heldout_heading_change = a.heading_rmse_deg / b.heading_rmse_deg - 1.0;
  }
  judgeCandidate(&score, c.options);
  return score;
}

std::optional<DroppedEffect> effectToDrop(const ModelState& model, const Predictor& predictor,
                                          const std::vector<Window>& train, const std::vector<Window>& test,
                                          const SelectionOptions& options) {
  const DeclaredModel declared;
  const SelectionContext context{predictor, train, test, test, options, declared, {}};
  std::optional<DroppedEffect> worst;
  for (const auto& effect : model.effects) {
    const FitResult reduced = fitOrKeep(without(model, effect->name()), predictor, train);
    const CandidateScore score = compareModels(effect->name(), model, reduced, context);
    if (score.accepted) continue;
    if (worst && score.delta_bic <= worst->score.delta_bic) continue;
    worst = DroppedEffect{effect->name(), score,
                          "dropped: against the rest of the model refitted without it, " + score.verdict.substr(10)};
  }
  return worst;
}

SelectionOutcome selectEffects(const SelectionContext& c) {
  SelectionOutcome out;
  out.fit = fitOrKeep(ModelState{}, c.predictor, c.train);
  const std::vector<std::string> names = candidateNames(c.options);
  for (;;) {
    SelectionRound round;
    round.model = out.fit.model.names();
    std::optional<Eigen::Vector4d> box;
    if (!out.fit.model.has("region_slip") &&
        std::find(names.begin(), names.end(), "region_slip") != names.end()) {
      box = proposeSlipRegion(out.fit.model, c.predictor, c.train, c.options.slip_cell_m, c.options.slip_min_z);
      if (box) out.slip_region = box;
    }
    double best_bic = 0.0;
    FitResult best_fit;
    for (const std::string& name : names) {
      const std::vector<std::string> effects = candidateEffects(name);
      ModelState candidate = out.fit.model;
      bool possible = true;
      for (const std::string& effect : effects) {
        if (candidate.has(effect) || (effect == "region_slip" && !box)) possible = false;
        if (!possible) break;
        if (effect == "region_slip") {
          candidate.add(std::make_shared<RegionSlipEffect>(c.declared, *box));
        } else {
          candidate.add(makeEffect(effect, c.declared));
        }
        if (effect == "lidar_time_offset" && c.lag.valid) candidate.parameters.back()[0] = c.lag.lag_s;
      }
      if (!possible) continue;
      const FitResult fit = fitModel(candidate, c.predictor, c.train);
      CandidateScore score = compareModels(name, fit.model, out.fit, c);
      const size_t first = out.fit.model.effects.size();
      for (size_t k = first; k < fit.model.effects.size(); ++k) {
        const auto parameter_names = fit.model.effects[k]->parameterNames();
        const Eigen::MatrixXd covariance = k < fit.covariance.size() ? fit.covariance[k] : Eigen::MatrixXd();
        for (size_t i = 0; i < parameter_names.size(); ++i) {
          score.parameter_names.push_back(effects.size() > 1 ? fit.model.effects[k]->name() + "." + parameter_names[i]
                                                             : parameter_names[i]);
          score.parameters.push_back(fit.model.parameters[k][i]);
          const long n = static_cast<long>(i);
          score.stddev.push_back(covariance.rows() > n ? std::sqrt(std::max(covariance(n, n), 0.0))
                                                       : std::numeric_limits<double>::quiet_NaN());
        }
      }
      if (score.accepted && (round.chosen.empty() || score.delta_bic < best_bic)) {
        best_bic = score.delta_bic;
        best_fit = fit;
        round.chosen = name;
      }
      round.scores.push_back(score);
    }
    out.rounds.push_back(round);
    if (round.chosen.empty()) break;
    out.fit = best_fit;
  }
  // Backward: every effect must still earn its place against the rest of the model.
  while (auto drop = effectToDrop(out.fit.model, c.predictor, c.train, c.test, c.options)) {
    out.fit = fitOrKeep(without(out.fit.model, drop->name), c.predictor, c.train);
    out.dropped.push_back(*drop);
  }
  return out;
}

}  // namespace cairn::calib
