#pragma once

// Which effects the odometry residuals support: forward selection (each round, every
// effect not yet in the model and every coupled group is fitted on the fitting part; the
// accepted one with the lowest BIC enters) and backward elimination by the same rule (an
// effect of the model is judged against the rest refitted without it). A slip region's box
// is proposed afresh every round from the residuals of the model so far, so that the
// other effects no longer paint the box.

#include <optional>
#include <vector>

#include "calib/calibrator.h"

namespace cairn::calib {

struct SelectionContext {
  const Predictor& predictor;
  const std::vector<Window>& train;      // fitting windows
  const std::vector<Window>& test;       // held-out fitting-length windows (the paired judgement)
  const std::vector<Window>& eval_test;  // held-out path-length windows (the reported figures)
  const SelectionOptions& options;
  const DeclaredModel& declared;
  LagEstimate lag;  // the time offset candidate starts here
};

double bic(const ModelState& model, const Predictor& predictor, const std::vector<Window>& windows);

// Fits `model` on the windows (no fit for an empty model; its residual scales either way).
FitResult fitOrKeep(const ModelState& model, const Predictor& predictor, const std::vector<Window>& windows);

// `with` against `without` (fitted on the fitting part, with its residual scales): ΔBIC on
// the fitting part, the paired held-out comparison, the figure changes, the verdict.
CandidateScore compareModels(const std::string& name, const ModelState& with, const FitResult& without,
                             const SelectionContext& context);

struct SelectionOutcome {
  FitResult fit;  // the chosen effects, fitted on the fitting part
  std::vector<SelectionRound> rounds;
  std::vector<DroppedEffect> dropped;
  std::optional<Eigen::Vector4d> slip_region;  // the last box proposed
};
SelectionOutcome selectEffects(const SelectionContext& context);

// The effects of a candidate name ("a" or "a+b").
std::vector<std::string> candidateEffects(const std::string& name);

}  // namespace cairn::calib
