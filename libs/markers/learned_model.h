#pragma once

// The learned marker localizers of the study, each one concept (what one sample is) and
// one learner (regressor.h, or the CNN):
//   per_marker  one sample per detected marker (the study's "concept 2"): the marker's id
//               (one-hot over the field's markers) or only its kind (floor, wall), its
//               rvec and tvec, optionally its four corners; out the robot's field pose
//               (x, y, sin yaw, cos yaw) or, with target "marker", the robot's pose in
//               that marker's floor frame, composed with the layout's marker pose. A
//               frame's per-marker poses are fused by LearnedLocalizer.
//   frame       one sample per frame (the study's "concept 1"): a fixed matrix, one row
//               per marker of the layout (present flag, four corners, rvec, tvec), rows of
//               markers not seen masked (zero after scaling, flag 0); one pose out.
//   image       the camera frame itself, by the CNN (cnn.h).
// Inputs are z-scored (masked entries over the rows that have them), targets scaled into
// [-0.8, 0.8] (the MLP's tanh range), both from the training set and saved with the model.
// A model file (cv::FileStorage, .yml or .yml.gz) holds its options, the layout's marker
// ids, the scaling and the learner; loading checks all of them.

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/options.h"
#include "core/pose2.h"
#include "markers/cnn.h"
#include "markers/dataset.h"
#include "markers/field_layout.h"
#include "markers/localization.h"
#include "markers/marker_detector.h"
#include "markers/metrics.h"
#include "markers/regressor.h"

namespace cairn::markers {

struct PerMarkerOptions {
  std::string id_input = "one_hot";  // one_hot, kind
  bool corners = false;
  std::string target = "field";  // field, marker
  template <class V> void visit(V& v) {
    v("id_input", id_input, options::OneOf{"one_hot", "kind"});
    v("corners", corners);
    v("target", target, options::OneOf{"field", "marker"});
  }
};

struct LearnedModelOptions {
  std::string concept = "per_marker";  // per_marker, frame, image
  PerMarkerOptions per_marker;
  RegressorOptions regressor;  // per_marker and frame
  CnnOptions cnn;              // image
  template <class V> void visit(V& v) {
    v("concept", concept, options::OneOf{"per_marker", "frame", "image"});
    v("per_marker", per_marker);
    v("regressor", regressor);
    v("cnn", cnn);
  }
};

class LearnedModel {
 public:
  LearnedModel(const FieldLayout& layout, LearnedModelOptions options);
  // Throws std::runtime_error naming the file and the problem.
  static LearnedModel load(const std::string& path, const FieldLayout& layout);

  const LearnedModelOptions& options() const { return options_; }
  std::string learner() const;  // mlp, rf, svm, knn, gb, cnn
  // Frames without a usable marker (or, for the image concept, without a thumbnail) are skipped.
  void train(const std::vector<Frame>& frames);
  bool trained() const;
  // per_marker: a pose for each marker that has one; frame: one pose; image: none.
  std::vector<Pose2> predict(const std::vector<MarkerDetection>& markers) const;
  // The image concept: the pose from a thumbnail (cnnThumbnail of the frame).
  std::optional<Pose2> predictImage(const cv::Mat& thumbnail) const;
  const std::vector<double>& trainingLosses() const { return losses_; }  // CNN, per epoch

  void save(const std::string& path) const;

  // The per-marker or frame features of `markers` (one row per sample; empty when none),
  // before scaling, and for each per-marker row the marker it came from.
  cv::Mat features(const std::vector<MarkerDetection>& markers, std::vector<const MarkerSpec*>* specs = nullptr) const;
  // Column c is present where column mask_column[c] is 1; -1: always present.
  const std::vector<int>& maskColumns() const { return mask_columns_; }
  // Z-scored features as the learner sees them.
  cv::Mat scaleInputs(const cv::Mat& features) const;

 private:
  void setUpFeatures();
  cv::Mat targetsOf(const Pose2& truth, const std::vector<const MarkerSpec*>& specs) const;
  Pose2 poseOf(const float* scaled_output, const MarkerSpec* spec) const;
  void fitScaling(const cv::Mat& inputs, const cv::Mat& targets);
  cv::Mat scaleTargets(const cv::Mat& targets) const;

  const FieldLayout& layout_;
  LearnedModelOptions options_;
  std::vector<int> mask_columns_;
  std::unique_ptr<Regressor> regressor_;
  std::unique_ptr<Cnn> cnn_;
  cv::Mat input_mean_, input_scale_, output_mid_, output_scale_;  // 1 x n, CV_32F
  std::vector<double> losses_;
};

// A learned model as a marker localizer. per_marker: the component-wise median of the
// markers' poses, then the mean of those within the outlier gates of `gating`; frame:
// the model's one pose. Markers of unknown id or seen beyond gating's
// max_joint_viewing_angle_deg are not used. The image concept localizes images
// (localizeImage) and has no pose from markers.
class LearnedLocalizer : public MarkerLocalizer {
 public:
  LearnedLocalizer(const FieldLayout& layout, const LearnedModel& model, AnalyticalOptions gating = {});
  std::string name() const override;
  LocalizationResult localize(const std::vector<MarkerDetection>& markers) const override;
  LocalizationResult localizeImage(const cv::Mat& grey) const;
  // A dataset frame: its thumbnail for the image concept, else its markers.
  LocalizationResult localize(const Frame& frame) const;

 private:
  const FieldLayout& layout_;
  const LearnedModel& model_;
  AnalyticalOptions gating_;
};

// k-fold cross-validation over frames (folds by a seeded shuffle of the frames, so a
// frame's markers never sit on both sides): each fold's model localizes the held-out
// frames through LearnedLocalizer; metrics over all of them. `coverage` gets the share
// of held-out frames with a pose.
PoseMetrics crossValidate(const FieldLayout& layout, const LearnedModelOptions& options, const std::vector<Frame>& frames,
                          int folds, uint64_t seed, double* coverage = nullptr);

}  // namespace cairn::markers
