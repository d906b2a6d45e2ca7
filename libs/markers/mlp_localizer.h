#pragma once

// The learned localizer, after the published concept "one sample per detected marker":
// the marker's id (one-hot over the field's markers), rvec and tvec in, the robot's
// x, y, sin(yaw), cos(yaw) out, by an MLP (OpenCV ml::ANN_MLP, RPROP). An image's
// markers each give a pose; the localizer fuses them like the analytical one.
//
// Training cost is bounded by a budget of multiply-adds (samples x weights x epochs),
// not by time, so that a run is deterministic and a huge network in the Bayesian
// optimisation gets the same compute as a small one.

#include <memory>
#include <string>
#include <vector>

#include <opencv2/ml.hpp>

#include "core/options.h"
#include "core/pose2.h"
#include "markers/field_layout.h"
#include "markers/localization.h"
#include "markers/marker_detector.h"
#include "markers/metrics.h"

namespace cairn::markers {

struct MlpOptions {
  int hidden_layers = 2;
  int neurons = 64;
  int max_epochs = 500;
  double budget_madds = 2e10;
  bool separate_outputs = false;  // one network each for x, y and yaw (sin, cos)
  template <class V> void visit(V& v) {
    v("hidden_layers", hidden_layers, options::Range(1, 11));
    v("neurons", neurons, options::Range(2, 1001));  // ANN_MLP needs two or more
    v("max_epochs", max_epochs, options::Range(1, 100000));
    v("budget_madds", budget_madds, options::Range(1e3, 1e16));
    v("separate_outputs", separate_outputs);
  }
};

// One detected marker with the pose the robot had.
struct MarkerSample {
  int id = 0;
  cv::Vec3d rvec{0, 0, 0};
  cv::Vec3d tvec{0, 0, 0};
  Pose2 truth;
};

struct PoseMetrics {
  RegressionMetrics x, y, yaw;
  // x and y MAE in metres plus 0.1 m per radian of yaw MAE: what the optimiser minimises.
  double objective() const { return x.mae + y.mae + 0.1 * yaw.mae; }
};
PoseMetrics poseMetrics(const std::vector<Pose2>& truth, const std::vector<Pose2>& predicted);

class MlpModel {
 public:
  MlpModel(const FieldLayout& layout, MlpOptions options);

  // Returns the epochs each network trained for.
  int train(const std::vector<MarkerSample>& samples);
  bool trained() const { return !nets_.empty(); }
  Pose2 predict(int id, const cv::Vec3d& rvec, const cv::Vec3d& tvec) const;
  std::vector<Pose2> predict(const std::vector<MarkerSample>& samples) const;

  void save(const std::string& path_prefix) const;  // <prefix>.<k>.yml per network
  void load(const std::string& path_prefix);
  const MlpOptions& options() const { return options_; }

 private:
  cv::Mat features(const std::vector<MarkerSample>& samples) const;
  // Inputs to z-scores and outputs into the activation's range, computed here rather
  // than by ANN_MLP, whose scaling divides by zero on a constant column.
  void fitScaling(const cv::Mat& inputs, const cv::Mat& targets);
  std::vector<std::vector<int>> outputGroups() const;

  const FieldLayout& layout_;
  MlpOptions options_;
  std::vector<cv::Ptr<cv::ml::ANN_MLP>> nets_;
  cv::Mat input_mean_, input_scale_, output_mid_, output_scale_;  // 1 x n, CV_32F
};

// k-fold cross-validation (folds by a seeded shuffle); metrics over all held-out folds.
PoseMetrics crossValidate(const FieldLayout& layout, const MlpOptions& options, const std::vector<MarkerSample>& samples,
                          int folds, uint64_t seed);

class MlpLocalizer : public MarkerLocalizer {
 public:
  MlpLocalizer(const FieldLayout& layout, const MlpModel& model, AnalyticalOptions gating = {});
  std::string name() const override { return "mlp"; }
  LocalizationResult localize(const std::vector<MarkerDetection>& markers) const override;

 private:
  const FieldLayout& layout_;
  const MlpModel& model_;
  AnalyticalOptions gating_;
};

}  // namespace cairn::markers
