#pragma once

// The calibration report: report.json (effects with parameters and standard deviations,
// before/after held-out errors, the config patch, the diagnosis and every selection
// round), report.md, config_patch.yaml, and residual-vs-cause plots (SVG).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "calib/calibrator.h"
#include "calib/scan_residuals.h"
#include "calib/truth_metrics.h"

namespace cairn::calib {

struct LoopIteration {
  int index = 0;
  int reference_poses = 0;
  std::vector<EffectEstimate> effects;  // chosen and fitted in this pass
  LagEstimate lag;
  std::vector<SelectionRound> rounds;
  std::vector<DroppedEffect> dropped;
  TruthMetrics slam_truth;  // the SLAM reference of this pass against ground truth
  ScanResidualFigures scan_residuals;         // of this pass's reference, held-out part, ranges as logged
  ScanResidualFigures scan_residuals_fitted;  // the same with the range model this pass found
};

// The sweep profiled with SLAM in the loop (sweep_profile.h): each trial's scan-to-map
// cost against the run at no sweep, and the verdict.
struct SweepProfileReport {
  struct Trial {
    double sweep_s = 0.0, fit_cost_m2 = 0.0, heldout_cost_m2 = 0.0;
    double fit_score = 0.0;  // the fitting blocks' mean log(cost at no sweep / cost here)
    std::map<long, double> fit_blocks, heldout_blocks;  // the costs per block of scan time
  };
  std::vector<Trial> trials;
  CandidateScore score;
};

struct LoopReport {
  std::string log_path, config_dir;
  DeclaredModel declared;
  TruthMetrics declared_slam_truth;  // SLAM as the stack ran it, against ground truth
  std::vector<LoopIteration> iterations;
  CalibrationResult final;  // the last pass
  bool converged = false;   // the last pass found the effects of the one before
  std::string stop_reason;  // settled, oscillating, pass limit, reference given
  bool reference_given = false;  // --reference: one pass against a given trajectory
  std::optional<SweepProfileReport> sweep_profile;  // scans without beam times only
};

nlohmann::json toJson(const LoopReport& report);
std::string toMarkdown(const LoopReport& report);
std::string configPatchYaml(const std::vector<EffectEstimate>& effects);
// Writes every file of the report into `dir` (created if needed); throws std::runtime_error.
void writeReport(const LoopReport& report, const std::string& dir);

}  // namespace cairn::calib
