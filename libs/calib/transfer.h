#pragma once

// A patch found on one log scored on another log of the same robot (cairn-calibrate
// --apply): SLAM is run with the declared model and with the patched one; the declared and
// the patched model then predict SLAM's motion over windows of fixed path length (nothing
// is fitted, so every window is held out), and the patch's effects are refitted on this log
// to show whether their values still hold.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "calib/calibrator.h"
#include "calib/truth_metrics.h"

namespace cairn::calib {

struct TransferFigures {
  ErrorFigures all, first_half, second_half;
};
// Errors of `model` over the path-length windows of `data`'s reference.
TransferFigures transferFigures(const ModelState& model, const PreparedData& data, const DeclaredModel& declared,
                                const WindowOptions& options);

// The odometry effects of `model` (scan-only ones left out) refitted on every window of
// `data`, described with their standard deviations.
std::vector<EffectEstimate> refitPatch(const ModelState& model, const PreparedData& data, const DeclaredModel& declared,
                                       const WindowOptions& options);

std::vector<EffectEstimate> describeModel(const ModelState& model, const std::vector<Eigen::MatrixXd>& covariance);

struct TransferReport {
  std::string log_path, config_dir, patch_path;
  std::vector<EffectEstimate> patch;  // the patch as effects
  std::vector<std::string> ignored;   // patch entries no effect reads
  std::vector<EffectEstimate> refitted;
  // Against the SLAM reference made with the patched model (the primary figures), and
  // against the one made with the declared model.
  TransferFigures declared_on_patched, patched_on_patched, declared_on_declared, patched_on_declared;
  // Odometry alone (wheel effects only) against ground truth, where the log has it.
  bool ground_truth = false;
  TransferFigures declared_on_truth, patched_on_truth;
  ScanResidualFigures scans_declared, scans_patched;  // each run's scans against its own map, read as its model says
  TruthMetrics slam_declared_truth, slam_patched_truth;
};

nlohmann::json toJson(const TransferReport& report);
std::string toMarkdown(const TransferReport& report);
// apply_report.json and apply_report.md in `dir`; throws std::runtime_error.
void writeTransferReport(const TransferReport& report, const std::string& dir);

}  // namespace cairn::calib
