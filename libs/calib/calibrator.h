#pragma once

// One pass of the loop over a fixed reference: windows, residuals of the declared model,
// diagnosis, forward selection of effects (BIC on the fitting part, error on the held-out
// part), a joint fit of the chosen effects, and the before/after errors.

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "calib/diagnosis.h"
#include "calib/estimator.h"
#include "calib/scan_residuals.h"

namespace cairn::calib {

struct SelectionOptions {
  std::vector<std::string> candidates{"wheel_radii", "track_width", "lidar_mount", "lidar_time_offset",
                                      "gyro_bias_scale", "range_scale", "range_bias", "region_slip"};
  double train_fraction = 0.5;            // the first part of the log fits, the rest scores
  double bic_margin = 10.0;               // an effect must lower BIC by more than this
  double min_heldout_improvement = 0.05;  // and the held-out weighted squares by this fraction
  // After the forward selection, an effect of the model that makes a held-out odometry
  // error figure (translation or heading RMSE over the evaluation windows, as reported in
  // `after`) worse than the model without it is dropped: worse means by more than this
  // fraction (material) and with the per-window squared errors, paired with and without,
  // up by more than heldout_worsening_z standard errors (not noise).
  double max_heldout_worsening = 0.02;
  double heldout_worsening_z = 2.0;
  // region_slip: the box is proposed from where SLAM saw a fraction of the predicted
  // motion (turns included): the slip fitted per grid cell of this size, a seed cell this
  // many standard errors from none, grown by neighbours at least half as far on the same
  // side; each edge of the cells' box then moves to where the fitted slip explains best.
  double slip_cell_m = 2.0;
  double slip_min_z = 4.0;
  template <class V> void visit(V& v) {
    v("candidates", candidates);
    v("slip_cell_m", slip_cell_m, options::Range(0.1, 100.0));
    v("slip_min_z", slip_min_z, options::Range(0.0, 100.0));
    v("train_fraction", train_fraction, options::Range(0.1, 0.9));
    v("bic_margin", bic_margin, options::Range(-1e6, 1e6));
    v("min_heldout_improvement", min_heldout_improvement, options::Range(-10.0, 1.0));
    v("max_heldout_worsening", max_heldout_worsening, options::Range(0.0, 10.0));
    v("heldout_worsening_z", heldout_worsening_z, options::Range(0.0, 100.0));
  }
};

struct CalibrationOptions {
  WindowOptions windows;
  SelectionOptions selection;
  ScanResidualOptions scan_residuals;
  template <class V> void visit(V& v) {
    v("windows", windows);
    v("selection", selection);
    v("scan_residuals", scan_residuals);
  }
};

struct CandidateScore {
  std::string name;
  double delta_bic = 0.0;            // BIC(with) - BIC(without) on the fitting part
  double heldout_improvement = 0.0;  // 1 - held-out weighted squares with / without
  // Held-out translation and heading RMSE over the evaluation windows, with / without - 1
  // (NaN when there are none, or for scan-only effects).
  double heldout_translation_change = std::numeric_limits<double>::quiet_NaN();
  double heldout_heading_change = std::numeric_limits<double>::quiet_NaN();
  bool accepted = false;
  std::string verdict;  // why it was accepted or rejected
};

// Sets accepted and verdict: an effect enters the model when it lowers BIC on the fitting
// part by more than bic_margin and the held-out weighted squares by more than
// min_heldout_improvement.
void judgeCandidate(CandidateScore* score, const SelectionOptions& options);

// An effect the forward selection took that the held-out error figures do not support:
// with it (and the rest of the model) a figure is worse than without it.
struct DroppedEffect {
  std::string name;
  double translation_change = 0.0;  // held-out translation RMSE with / without - 1
  double heading_change = 0.0;      // held-out heading RMSE with / without - 1
  double translation_z = 0.0, heading_z = 0.0;  // paired rise of the squared errors in standard errors
  std::string verdict;
};
// The effect to drop from `model` (fitted on `train`), if any: of those that make a
// held-out error figure over `eval_test` materially and significantly worse than the
// rest refitted without them, the one with the largest rise in standard errors.
std::optional<DroppedEffect> effectToDrop(const ModelState& model, const Predictor& predictor,
                                          const std::vector<Window>& train, const std::vector<Window>& eval_test,
                                          const SelectionOptions& options);

struct SelectionRound {
  std::vector<std::string> model;  // effects before this round
  std::vector<CandidateScore> scores;
  std::string chosen;  // empty: nothing significant remains
};

// Held-out errors of one model over fixed-length windows against the reference.
struct ErrorFigures {
  int windows = 0;
  double translation_rmse_m = 0.0;
  double translation_per_path_percent = 0.0;  // RMS of error / path length
  double heading_rmse_deg = 0.0;
  double gyro_heading_rmse_deg = 0.0;
  std::map<std::string, double> asMap() const;
};

struct EffectEstimate {
  std::string name;
  std::string description;
  std::vector<std::string> parameter_names;
  std::vector<double> parameters;
  std::vector<double> stddev;  // NaN when the covariance could not be computed
  std::vector<ReportedValue> reported;
  std::vector<double> reported_stddev;
  std::vector<PatchEntry> patch;
};

struct CalibrationResult {
  int num_fit_windows = 0, num_test_windows = 0;
  LagEstimate lag;
  std::vector<SelectionRound> rounds;
  std::vector<DroppedEffect> dropped;  // taken by the forward selection, dropped on the held-out figures
  ModelState final_model;  // chosen effects, fitted on all windows
  std::vector<EffectEstimate> effects;
  std::string fit_summary;
  ErrorFigures before, after;  // held-out: declared model vs model fitted on the first part
  std::vector<Window> windows;
  std::vector<WindowResidual> residuals_before, residuals_after;  // all windows, declared vs final
  std::vector<CauseRelation> relations_before, relations_after;
  double split_s = 0.0;  // fitting part before, held-out part after (seconds since the epoch)
  RangeBiasFit range_bias;  // when range_bias is a candidate and there are scans
  std::optional<Eigen::Vector4d> slip_region;  // the box region_slip was tried with, if one was proposed
};

// The data in seconds since an epoch, ready for the passes of the loop.
struct PreparedData {
  Utime epoch = 0;
  WheelTrack wheels;
  GyroTrack gyro;
  std::vector<TimedPose> reference;
  const std::vector<LaserScan>* scans = nullptr;  // for scan-only effects (range bias)
  double scan_time_shift_s = 0.0;
};
// `scans` (may be null: no scan-only effects) must outlive the result.
PreparedData prepare(const CalibData& data, double scan_time_shift_s, const std::vector<LaserScan>* scans = nullptr);

CalibrationResult calibrate(const PreparedData& data, const DeclaredModel& declared,
                            const CalibrationOptions& options);

// The box (x_min, y_min, x_max, y_max) where the wheels slip, if the residuals of `model`
// point to one.
std::optional<Eigen::Vector4d> proposeSlipRegion(const ModelState& model, const Predictor& predictor,
                                                 const std::vector<Window>& windows, const SelectionOptions& options);

// Errors of `model` over the windows against their reference; with `squares`, also each
// window's squared translation error (m^2) and squared heading error (rad^2).
ErrorFigures errorFigures(const ModelState& model, const Predictor& predictor, const std::vector<Window>& windows,
                          std::vector<Eigen::Vector2d>* squares = nullptr);

}  // namespace cairn::calib
