#pragma once

// One pass of the loop over a fixed reference: windows, residuals of the declared model,
// diagnosis, forward selection of effects (BIC on the fitting part, paired errors on the
// held-out part), backward elimination by the same rule, a joint fit of the chosen
// effects, the scan-only effects, the before/after errors, and what the model still lacks.

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "calib/diagnosis.h"
#include "calib/estimator.h"
#include "calib/scan_effects.h"
#include "calib/scan_residuals.h"

namespace cairn::calib {

struct SelectionOptions {
  std::vector<std::string> candidates{"wheel_radii",     "track_width", "lidar_mount", "lidar_time_offset",
                                      "gyro_bias_scale", "range_scale", "range_bias",  "region_slip",
                                      "lidar_sweep"};
  // Effects that can hide each other (unequal wheel radii and the track width both turn
  // the base) are also tried together, as one candidate.
  std::vector<std::vector<std::string>> coupled{{"wheel_radii", "track_width"}};
  double train_fraction = 0.5;            // the first part of the log fits, the rest scores
  double bic_margin = 10.0;               // an effect must lower BIC on the fitting part by more than this
  // and improve the held-out windows its prediction touches, paired window by window, by
  // more than heldout_min_z standard errors and min_heldout_improvement of their squares.
  double heldout_min_z = 2.0;
  double min_heldout_improvement = 0.02;
  // Scan-only effects (range bias, lidar sweep): the fitting part's scans must improve by
  // more than scan_fit_min_z standard errors, per block of scan_block_s, and the held-out
  // blocks as above.
  double scan_fit_min_z = 4.0;
  double scan_block_s = 2.0;
  // lidar_sweep (scans without beam times): after the passes, the sweep is profiled with
  // SLAM re-run on scans de-swept at each trial value (sweep_profile.h) and judged by the
  // scan rule above on the scans at those poses; held at the poses of SLAM on the bent
  // scans, most of a sweep is absorbed by them.
  bool sweep_slam_profile = true;
  // region_slip: the box is proposed from where SLAM saw a fraction of the predicted
  // motion (turns included): the slip fitted per grid cell of this size, a seed cell this
  // many standard errors from none, grown by neighbours at least half as far on the same
  // side; each edge of the cells' box then moves to where the fitted slip explains best.
  double slip_cell_m = 2.0;
  double slip_min_z = 4.0;
  template <class V> void visit(V& v) {
    v("candidates", candidates);
    v("coupled", coupled);
    v("slip_cell_m", slip_cell_m, options::Range(0.1, 100.0));
    v("slip_min_z", slip_min_z, options::Range(0.0, 100.0));
    v("train_fraction", train_fraction, options::Range(0.1, 0.9));
    v("bic_margin", bic_margin, options::Range(-1e6, 1e6));
    v("heldout_min_z", heldout_min_z, options::Range(-100.0, 100.0));
    v("min_heldout_improvement", min_heldout_improvement, options::Range(-10.0, 1.0));
    v("scan_fit_min_z", scan_fit_min_z, options::Range(0.0, 100.0));
    v("scan_block_s", scan_block_s, options::Range(0.1, 3600.0));
    v("sweep_slam_profile", sweep_slam_profile);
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
  std::string name;  // an effect, or coupled effects joined by '+'
  // Odometry effects: BIC(with) - BIC(without) on the fitting part. Scan-only effects:
  // NaN, and fit_z says how many standard errors the fitting part's scans improved by.
  double delta_bic = 0.0;
  double fit_z = std::numeric_limits<double>::quiet_NaN();
  double heldout_improvement = 0.0;  // 1 - held-out squares with / without, over the windows it touches
  double heldout_z = 0.0;            // their paired improvement in standard errors
  int heldout_windows = 0;           // held-out windows (or scan blocks) it touches
  // Held-out translation and heading RMSE over the evaluation windows, with / without - 1
  // (NaN when there are none, or for scan-only effects).
  double heldout_translation_change = std::numeric_limits<double>::quiet_NaN();
  double heldout_heading_change = std::numeric_limits<double>::quiet_NaN();
  bool accepted = false;
  std::string verdict;  // why it was accepted or rejected
  // The candidate's own parameters as fitted with the model of its round, and their
  // standard deviations (what the log can tell about it, accepted or not).
  std::vector<std::string> parameter_names;
  std::vector<double> parameters, stddev;
};

// Sets accepted and verdict from the scores and the options (the same rule for a new
// candidate and for an effect of the model judged against the model without it).
void judgeCandidate(CandidateScore* score, const SelectionOptions& options);

// An effect the forward selection took that no longer earns its place: against the rest
// of the model (refitted without it) it fails the rule a new candidate must pass.
struct DroppedEffect {
  std::string name;
  CandidateScore score;  // the model with it against the model without it
  std::string verdict;
};
// The effect to drop from `model` (fitted on `train`), if any: of those that fail
// judgeCandidate against the rest refitted without them, the one with the highest ΔBIC.
std::optional<DroppedEffect> effectToDrop(const ModelState& model, const Predictor& predictor,
                                          const std::vector<Window>& train, const std::vector<Window>& test,
                                          const SelectionOptions& options);

struct SelectionRound {
  std::vector<std::string> model;  // effects before this round
  std::vector<CandidateScore> scores;
  std::string chosen;  // empty: nothing significant remains
};

// Held-out errors of one model over fixed-length windows against the reference.
struct ErrorFigures {
  int windows = 0;
  int translation_windows = 0;  // of them, those whose scans constrain the translation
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
  std::optional<Eigen::Vector4d> slip_region;  // the box region_slip was last tried with, if one was proposed
  // The held-out part's scan-to-map residuals at this reference: ranges as logged, and
  // read with the scan-only effects found (and the sweep of the final model).
  ScanResidualFigures scan_heldout_declared, scan_heldout_fitted;
  ScanModel scan_model;                        // the scan-only effects found
  std::vector<Eigen::Vector3d> scan_twists;    // per scan, under the final model (for a sweep)
  std::vector<Lack> lacks;                     // residual structure the final model leaves
  // Where the pass's CPU time went (seconds): selection, scan-only effects, the diagnosis.
  double selection_s = 0.0, scan_effects_s = 0.0, diagnosis_s = 0.0;
};

// An effect's parameters, its reported values and their standard deviations (by linear
// propagation of `covariance`; NaN when it is empty), and its patch.
EffectEstimate describeEffect(const Effect& effect, const std::vector<double>& parameters,
                              const Eigen::MatrixXd& covariance);

// The data in seconds since an epoch, ready for the passes of the loop.
struct PreparedData {
  Utime epoch = 0;
  WheelTrack wheels;
  GyroTrack gyro;
  std::vector<TimedPose> reference;
  const std::vector<LaserScan>* scans = nullptr;  // for scan-only effects (range bias, sweep)
  double scan_time_shift_s = 0.0;
  bool scans_have_beam_times = true;  // false: a sweep is a candidate (lidar_sweep)
  // A sweep judged by its profile with SLAM in the loop (sweep_profile.h): taken as it is
  // (when accepted) instead of being fitted at the reference's poses. Must outlive the result.
  const CandidateScore* profiled_sweep = nullptr;
};
// `scans` (may be null: no scan-only effects) must outlive the result.
PreparedData prepare(const CalibData& data, double scan_time_shift_s, const std::vector<LaserScan>* scans = nullptr);

CalibrationResult calibrate(const PreparedData& data, const DeclaredModel& declared,
                            const CalibrationOptions& options);

// Errors of `model` over the windows against their reference (translation over the
// windows whose scans constrain it).
ErrorFigures errorFigures(const ModelState& model, const Predictor& predictor, const std::vector<Window>& windows);

// The data's windows of a kind, marked where the scans do not constrain the translation.
std::vector<Window> observedWindows(const PreparedData& data, const WindowOptions& options, WindowKind kind);

}  // namespace cairn::calib
