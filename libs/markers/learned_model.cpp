#include "markers/learned_model.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

#include "core/angles.h"

namespace cairn::markers {
namespace {

constexpr const char* kFormat = "cairn-marker-model-1";
constexpr int kFrameColumns = 15;  // present, 4 corners, rvec, tvec

bool hasPose(const MarkerDetection& d) { return d.known && d.pose_valid; }

// The marker's floor frame: its position on the floor and its yaw (a wall marker's normal).
Pose2 markerFloorPose(const MarkerSpec& spec) { return Pose2(spec.x_m, spec.y_m, spec.yaw_rad); }

void putPose(const MarkerDetection& d, float* row) {
  for (int k = 0; k < 3; ++k) {
    row[k] = static_cast<float>(d.rvec_camera_marker[k]);
    row[3 + k] = static_cast<float>(d.tvec_camera_marker_m[k]);
  }
}

void putCorners(const MarkerDetection& d, float* row) {
  for (int k = 0; k < 4; ++k) {
    row[2 * k] = d.corners_px[static_cast<size_t>(k)].x;
    row[2 * k + 1] = d.corners_px[static_cast<size_t>(k)].y;
  }
}

}  // namespace

LearnedModel::LearnedModel(const FieldLayout& layout, LearnedModelOptions options)
    : layout_(layout), options_(std::move(options)) {
  setUpFeatures();
  if (options_.concept == "image") {
    cnn_ = std::make_unique<Cnn>(options_.cnn, 4);
  } else {
    regressor_ = makeRegressor(options_.regressor);
  }
}

std::string LearnedModel::learner() const { return options_.concept == "image" ? "cnn" : options_.regressor.kind; }

void LearnedModel::setUpFeatures() {
  mask_columns_.clear();
  const int markers = static_cast<int>(layout_.markers().size());
  if (options_.concept == "per_marker") {
    const int ids = options_.per_marker.id_input == "one_hot" ? markers : 2;
    mask_columns_.assign(static_cast<size_t>(ids + 6 + (options_.per_marker.corners ? 8 : 0)), -1);
  } else if (options_.concept == "frame") {
    for (int m = 0; m < markers; ++m) {
      mask_columns_.push_back(-1);
      for (int k = 1; k < kFrameColumns; ++k) mask_columns_.push_back(m * kFrameColumns);
    }
  }
}

cv::Mat LearnedModel::features(const std::vector<MarkerDetection>& markers, std::vector<const MarkerSpec*>* specs) const {
  const int cols = static_cast<int>(mask_columns_.size());
  if (specs) specs->clear();
  if (options_.concept == "frame") {
    cv::Mat row = cv::Mat::zeros(1, cols, CV_32F);
    bool any = false;
    for (const auto& d : markers) {
      const int index = layout_.indexOf(d.id);
      if (!hasPose(d) || index < 0) continue;
      float* slot = row.ptr<float>() + index * kFrameColumns;
      if (slot[0] != 0.0f) continue;  // an id seen twice: the first stands
      slot[0] = 1.0f;
      putCorners(d, slot + 1);
      putPose(d, slot + 9);
      any = true;
    }
    return any ? row : cv::Mat();
  }
  if (options_.concept != "per_marker") return cv::Mat();
  const auto& o = options_.per_marker;
  const int ids = o.id_input == "one_hot" ? static_cast<int>(layout_.markers().size()) : 2;
  cv::Mat out(0, cols, CV_32F);
  for (const auto& d : markers) {
    const MarkerSpec* spec = layout_.find(d.id);
    if (!hasPose(d) || !spec) continue;
    cv::Mat row = cv::Mat::zeros(1, cols, CV_32F);
    float* r = row.ptr<float>();
    r[o.id_input == "one_hot" ? layout_.indexOf(d.id) : (spec->kind == "wall" ? 1 : 0)] = 1.0f;
    putPose(d, r + ids);
    if (o.corners) putCorners(d, r + ids + 6);
    out.push_back(row);
    if (specs) specs->push_back(spec);
  }
  return out;
}

cv::Mat LearnedModel::targetsOf(const Pose2& truth, const std::vector<const MarkerSpec*>& specs) const {
  const bool relative = options_.concept == "per_marker" && options_.per_marker.target == "marker";
  const size_t rows = options_.concept == "per_marker" ? specs.size() : 1;
  cv::Mat out(static_cast<int>(rows), 4, CV_32F);
  for (size_t i = 0; i < rows; ++i) {
    const Pose2 p = relative ? markerFloorPose(*specs[i]).inverse() * truth : truth;
    float* r = out.ptr<float>(static_cast<int>(i));
    r[0] = static_cast<float>(p.x());
    r[1] = static_cast<float>(p.y());
    r[2] = static_cast<float>(std::sin(p.yaw()));
    r[3] = static_cast<float>(std::cos(p.yaw()));
  }
  return out;
}

Pose2 LearnedModel::poseOf(const float* scaled, const MarkerSpec* spec) const {
  float v[4];
  for (int k = 0; k < 4; ++k) v[k] = scaled[k] / output_scale_.at<float>(k) + output_mid_.at<float>(k);
  const Pose2 p(v[0], v[1], std::atan2(v[2], v[3]));
  const bool relative = options_.concept == "per_marker" && options_.per_marker.target == "marker";
  return relative && spec ? markerFloorPose(*spec) * p : p;
}

void LearnedModel::fitScaling(const cv::Mat& inputs, const cv::Mat& targets) {
  input_mean_ = cv::Mat::zeros(1, inputs.cols, CV_32F);
  input_scale_ = cv::Mat::ones(1, inputs.cols, CV_32F);
  for (int c = 0; c < inputs.cols; ++c) {
    const int mask = mask_columns_.empty() ? -1 : mask_columns_[static_cast<size_t>(c)];
    double sum = 0.0, sq = 0.0;
    int n = 0;
    for (int r = 0; r < inputs.rows; ++r) {
      if (mask >= 0 && inputs.at<float>(r, mask) == 0.0f) continue;
      const double v = inputs.at<float>(r, c);
      sum += v;
      sq += v * v;
      ++n;
    }
    if (n == 0) continue;
    const double mean = sum / n, sd = std::sqrt(std::max(sq / n - mean * mean, 0.0));
    input_mean_.at<float>(c) = static_cast<float>(mean);
    input_scale_.at<float>(c) = static_cast<float>(1.0 / std::max(sd, 1e-6));
  }
  output_mid_.create(1, targets.cols, CV_32F);
  output_scale_.create(1, targets.cols, CV_32F);
  for (int c = 0; c < targets.cols; ++c) {
    double lo, hi;
    cv::minMaxLoc(targets.col(c), &lo, &hi);
    output_mid_.at<float>(c) = static_cast<float>((lo + hi) / 2.0);
    output_scale_.at<float>(c) = static_cast<float>(0.8 / std::max((hi - lo) / 2.0, 1e-6));
  }
}

cv::Mat LearnedModel::scaleInputs(const cv::Mat& features) const {
  cv::Mat out(features.rows, features.cols, CV_32F);
  for (int r = 0; r < features.rows; ++r) {
    const float* in = features.ptr<float>(r);
    float* o = out.ptr<float>(r);
    for (int c = 0; c < features.cols; ++c) {
      const int mask = mask_columns_[static_cast<size_t>(c)];
      o[c] = mask >= 0 && in[mask] == 0.0f ? 0.0f : (in[c] - input_mean_.at<float>(c)) * input_scale_.at<float>(c);
    }
  }
  return out;
}

cv::Mat LearnedModel::scaleTargets(const cv::Mat& targets) const {
  cv::Mat out = targets.clone();
  for (int r = 0; r < out.rows; ++r) out.row(r) = (out.row(r) - output_mid_).mul(output_scale_);
  return out;
}

void LearnedModel::train(const std::vector<Frame>& frames) {
  losses_.clear();
  cv::Mat inputs, targets;
  std::vector<cv::Mat> thumbnails;
  for (const auto& frame : frames) {
    if (options_.concept == "image") {
      if (frame.thumbnail.empty()) continue;
      thumbnails.push_back(frame.thumbnail);
      targets.push_back(targetsOf(frame.truth, {}));
      continue;
    }
    std::vector<const MarkerSpec*> specs;
    const cv::Mat rows = features(frame.detection.markers, &specs);
    if (rows.empty()) continue;
    inputs.push_back(rows);
    targets.push_back(targetsOf(frame.truth, specs));
  }
  if (targets.empty()) throw std::invalid_argument("learned model: no training samples");
  fitScaling(inputs.empty() ? cv::Mat(targets.rows, 0, CV_32F) : inputs, targets);
  if (cnn_) {
    cnn_ = std::make_unique<Cnn>(options_.cnn, 4);
    losses_ = cnn_->train(thumbnails, scaleTargets(targets));
  } else {
    regressor_ = makeRegressor(options_.regressor);
    regressor_->train(scaleInputs(inputs), scaleTargets(targets));
  }
}

bool LearnedModel::trained() const { return cnn_ ? !output_mid_.empty() : regressor_ && regressor_->trained(); }

std::vector<Pose2> LearnedModel::predict(const std::vector<MarkerDetection>& markers) const {
  std::vector<Pose2> out;
  if (!regressor_ || !trained()) return out;
  std::vector<const MarkerSpec*> specs;
  const cv::Mat rows = features(markers, &specs);
  if (rows.empty()) return out;
  const cv::Mat outputs = regressor_->predict(scaleInputs(rows));
  for (int r = 0; r < outputs.rows; ++r) {
    out.push_back(poseOf(outputs.ptr<float>(r), specs.empty() ? nullptr : specs[static_cast<size_t>(r)]));
  }
  return out;
}

std::optional<Pose2> LearnedModel::predictImage(const cv::Mat& thumbnail) const {
  if (!cnn_ || !trained()) return std::nullopt;
  const cv::Mat outputs = cnn_->predict({thumbnail});
  return poseOf(outputs.ptr<float>(0), nullptr);
}

void LearnedModel::save(const std::string& path) const {
  if (!trained()) throw std::logic_error("learned model: save before train");
  cv::FileStorage fs(path, cv::FileStorage::WRITE);
  if (!fs.isOpened()) throw std::runtime_error(path + ": cannot write");
  std::vector<int> ids;
  for (const auto& m : layout_.markers()) ids.push_back(m.id);
  fs << "format" << kFormat << "options" << options::toYaml(options_) << "marker_ids" << ids;
  fs << "input_mean" << input_mean_ << "input_scale" << input_scale_ << "output_mid" << output_mid_ << "output_scale"
     << output_scale_;
  fs << "learner" << "{";
  if (cnn_) {
    cnn_->write(fs);
  } else {
    regressor_->write(fs);
  }
  fs << "}";
}

LearnedModel LearnedModel::load(const std::string& path, const FieldLayout& layout) {
  cv::FileStorage fs;
  try {
    fs.open(path, cv::FileStorage::READ);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path + ": not a model file (" + e.what() + ")");
  }
  if (!fs.isOpened()) throw std::runtime_error(path + ": cannot read");
  if (fs["format"].empty() || static_cast<std::string>(fs["format"]) != kFormat) {
    throw std::runtime_error(path + ": not a " + std::string(kFormat) + " file");
  }
  LearnedModelOptions options;
  try {
    options = options::loadString<LearnedModelOptions>(static_cast<std::string>(fs["options"]), path + ": options");
  } catch (const std::exception& e) {
    throw std::runtime_error(e.what());
  }
  std::vector<int> ids, expected;
  fs["marker_ids"] >> ids;
  for (const auto& m : layout.markers()) expected.push_back(m.id);
  if (ids != expected) throw std::runtime_error(path + ": trained on another field layout (marker ids differ)");
  LearnedModel model(layout, options);
  fs["input_mean"] >> model.input_mean_;
  fs["input_scale"] >> model.input_scale_;
  fs["output_mid"] >> model.output_mid_;
  fs["output_scale"] >> model.output_scale_;
  const int inputs = static_cast<int>(model.mask_columns_.size());
  if (model.output_mid_.cols != 4 || model.output_scale_.cols != 4 || model.input_mean_.cols != inputs ||
      model.input_scale_.cols != inputs) {
    throw std::runtime_error(path + ": scaling does not match the model's features");
  }
  try {
    if (model.cnn_) {
      model.cnn_->read(fs["learner"]);
    } else {
      model.regressor_->read(fs["learner"]);
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  return model;
}

LearnedLocalizer::LearnedLocalizer(const FieldLayout& layout, const LearnedModel& model, AnalyticalOptions gating)
    : layout_(layout), model_(model), gating_(std::move(gating)) {}

std::string LearnedLocalizer::name() const {
  const auto& o = model_.options();
  return model_.learner() + " " + (o.concept == "per_marker" ? "per-marker" : o.concept);
}

LocalizationResult LearnedLocalizer::localize(const std::vector<MarkerDetection>& markers) const {
  LocalizationResult result;
  if (markers.empty()) return result;
  std::vector<MarkerDetection> usable;
  for (const auto& d : markers) {
    if (!d.known || !layout_.find(d.id)) {
      ++result.unknown_id;
    } else if (!d.pose_valid || d.viewing_angle_rad > degToRad(gating_.max_joint_viewing_angle_deg)) {
      ++result.grazing;
    } else {
      usable.push_back(d);
    }
  }
  const auto poses = model_.predict(usable);
  if (poses.empty()) {
    result.status = LocalizationStatus::kNoUsableMarkers;
    return result;
  }
  // The per-marker predictions vote: the component-wise median, then the mean of those near it.
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  std::vector<double> xs, ys, ss, cs;
  for (const auto& p : poses) {
    xs.push_back(p.x());
    ys.push_back(p.y());
    ss.push_back(std::sin(p.yaw()));
    cs.push_back(std::cos(p.yaw()));
  }
  const Pose2 centre(median(xs), median(ys), std::atan2(median(ss), median(cs)));
  std::vector<Pose2> inliers;
  for (const auto& p : poses) {
    if ((p.translation() - centre.translation()).norm() <= gating_.outlier_distance_m &&
        std::abs(angleDiff(p.yaw(), centre.yaw())) <= degToRad(gating_.outlier_yaw_deg)) {
      inliers.push_back(p);
    } else {
      ++result.outliers;
    }
  }
  if (inliers.empty()) {
    result.status = LocalizationStatus::kAllOutliers;
    return result;
  }
  result.T_field_base = weightedMean(inliers, std::vector<double>(inliers.size(), 1.0));
  result.used = static_cast<int>(usable.size()) - result.outliers;
  result.covariance = Eigen::Vector3d(1e-4, 1e-4, 3e-3).asDiagonal() * (1.0 / static_cast<double>(inliers.size()));
  result.status = LocalizationStatus::kOk;
  return result;
}

LocalizationResult LearnedLocalizer::localizeImage(const cv::Mat& grey) const {
  LocalizationResult result;
  if (grey.empty()) return result;
  Frame frame;
  frame.thumbnail = cnnThumbnail(grey, model_.options().cnn);
  result = localize(frame);
  if (!result.ok()) result.status = LocalizationStatus::kNoUsableMarkers;
  return result;
}

LocalizationResult LearnedLocalizer::localize(const Frame& frame) const {
  if (model_.options().concept != "image") return localize(frame.detection.markers);
  LocalizationResult result;
  if (const auto pose = model_.predictImage(frame.thumbnail)) {
    result.T_field_base = *pose;
    result.covariance = Eigen::Vector3d(1e-4, 1e-4, 3e-3).asDiagonal();
    result.status = LocalizationStatus::kOk;
  }
  return result;
}

PoseMetrics crossValidate(const FieldLayout& layout, const LearnedModelOptions& options, const std::vector<Frame>& frames,
                          int folds, uint64_t seed, double* coverage) {
  std::vector<size_t> order(frames.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937_64(seed));
  std::vector<Pose2> truth, predicted;
  size_t tested = 0;
  for (int f = 0; f < folds; ++f) {
    std::vector<Frame> train, test;
    for (size_t i = 0; i < order.size(); ++i) {
      (static_cast<int>(i % static_cast<size_t>(folds)) == f ? test : train).push_back(frames[order[i]]);
    }
    LearnedModel model(layout, options);
    model.train(train);
    const LearnedLocalizer localizer(layout, model);
    for (const auto& frame : test) {
      ++tested;
      const LocalizationResult r = localizer.localize(frame);
      if (!r.ok()) continue;
      truth.push_back(frame.truth);
      predicted.push_back(r.T_field_base);
    }
  }
  if (coverage) *coverage = tested ? static_cast<double>(truth.size()) / static_cast<double>(tested) : 0.0;
  return poseMetrics(truth, predicted);
}

}  // namespace cairn::markers
