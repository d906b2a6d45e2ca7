#pragma once

// One pass of the loop over a fixed reference: windows, residuals of the declared model,
// diagnosis, forward selection of effects (BIC on the fitting part, error on the held-out
// part), a joint fit of the chosen effects, and the before/after errors.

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
  // region_slip: the box is proposed from where the forward residual per metre departs
  // from its median: grid cells of this size, a seed cell this many standard errors off,
  // grown by neighbours at least half as far off on the same side.
  double slip_cell_m = 2.0;
  double slip_min_z = 4.0;
  template <class V> void visit(V& v) {
    v("candidates", candidates);
    v("slip_cell_m", slip_cell_m, options::Range(0.1, 100.0));
    v("slip_min_z", slip_min_z, options::Range(0.0, 100.0));
    v("train_fraction", train_fraction, options::Range(0.1, 0.9));
    v("bic_margin", bic_margin, options::Range(-1e6, 1e6));
    v("min_heldout_improvement", min_heldout_improvement, options::Range(-10.0, 1.0));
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
  bool accepted = false;
};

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

// The box (x_min, y_min, x_max, y_max) where the wheels slip, if the forward residuals of
// `model` per metre of path point to one.
std::optional<Eigen::Vector4d> proposeSlipRegion(const ModelState& model, const Predictor& predictor,
                                                 const std::vector<Window>& windows, const SelectionOptions& options);

// Errors of `model` over the windows against their reference.
ErrorFigures errorFigures(const ModelState& model, const Predictor& predictor, const std::vector<Window>& windows);

}  // namespace cairn::calib
