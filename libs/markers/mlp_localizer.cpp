#include "markers/mlp_localizer.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

#include <opencv2/core/persistence.hpp>

#include "core/angles.h"

namespace cairn::markers {

PoseMetrics poseMetrics(const std::vector<Pose2>& truth, const std::vector<Pose2>& predicted) {
  std::vector<double> tx, ty, tyaw, px, py, pyaw;
  for (size_t i = 0; i < truth.size() && i < predicted.size(); ++i) {
    tx.push_back(truth[i].x());
    ty.push_back(truth[i].y());
    tyaw.push_back(truth[i].yaw());
    px.push_back(predicted[i].x());
    py.push_back(predicted[i].y());
    pyaw.push_back(predicted[i].yaw());
  }
  return {regressionMetrics(tx, px), regressionMetrics(ty, py), regressionMetrics(tyaw, pyaw, true)};
}

MlpModel::MlpModel(const FieldLayout& layout, MlpOptions options) : layout_(layout), options_(std::move(options)) {}

cv::Mat MlpModel::features(const std::vector<MarkerSample>& samples) const {
  const int ids = static_cast<int>(layout_.markers().size());
  cv::Mat out = cv::Mat::zeros(static_cast<int>(samples.size()), ids + 6, CV_32F);
  for (size_t i = 0; i < samples.size(); ++i) {
    float* row = out.ptr<float>(static_cast<int>(i));
    const int index = layout_.indexOf(samples[i].id);
    if (index >= 0) row[index] = 1.0f;
    for (int k = 0; k < 3; ++k) {
      row[ids + k] = static_cast<float>(samples[i].rvec[k]);
      row[ids + 3 + k] = static_cast<float>(samples[i].tvec[k]);
    }
  }
  return out;
}

std::vector<std::vector<int>> MlpModel::outputGroups() const {
  if (options_.separate_outputs) return {{0}, {1}, {2, 3}};
  return {{0, 1, 2, 3}};
}

void MlpModel::fitScaling(const cv::Mat& inputs, const cv::Mat& targets) {
  input_mean_.create(1, inputs.cols, CV_32F);
  input_scale_.create(1, inputs.cols, CV_32F);
  for (int c = 0; c < inputs.cols; ++c) {
    cv::Scalar mean, sd;
    cv::meanStdDev(inputs.col(c), mean, sd);
    input_mean_.at<float>(c) = static_cast<float>(mean[0]);
    input_scale_.at<float>(c) = static_cast<float>(1.0 / std::max(sd[0], 1e-6));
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

int MlpModel::train(const std::vector<MarkerSample>& samples) {
  nets_.clear();
  if (samples.empty()) return 0;
  cv::Mat inputs = features(samples);
  cv::Mat targets(static_cast<int>(samples.size()), 4, CV_32F);
  for (size_t i = 0; i < samples.size(); ++i) {
    float* row = targets.ptr<float>(static_cast<int>(i));
    row[0] = static_cast<float>(samples[i].truth.x());
    row[1] = static_cast<float>(samples[i].truth.y());
    row[2] = static_cast<float>(std::sin(samples[i].truth.yaw()));
    row[3] = static_cast<float>(std::cos(samples[i].truth.yaw()));
  }
  fitScaling(inputs, targets);
  for (int r = 0; r < inputs.rows; ++r) {
    inputs.row(r) = (inputs.row(r) - input_mean_).mul(input_scale_);
    targets.row(r) = (targets.row(r) - output_mid_).mul(output_scale_);
  }
  int epochs = 0;
  for (const auto& group : outputGroups()) {
    std::vector<int> sizes = {inputs.cols};
    for (int l = 0; l < options_.hidden_layers; ++l) sizes.push_back(options_.neurons);
    sizes.push_back(static_cast<int>(group.size()));
    double weights = 0.0;
    for (size_t l = 1; l < sizes.size(); ++l) weights += static_cast<double>(sizes[l - 1] + 1) * sizes[l];
    epochs = static_cast<int>(std::clamp(options_.budget_madds / (weights * static_cast<double>(samples.size())), 1.0,
                                         static_cast<double>(options_.max_epochs)));
    cv::Mat group_targets(targets.rows, static_cast<int>(group.size()), CV_32F);
    for (size_t g = 0; g < group.size(); ++g) targets.col(group[g]).copyTo(group_targets.col(static_cast<int>(g)));

    auto net = cv::ml::ANN_MLP::create();
    net->setLayerSizes(sizes);
    net->setTrainMethod(cv::ml::ANN_MLP::BACKPROP, 0.01, 0.1);
    net->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, epochs, 0.0));
    net->setActivationFunction(cv::ml::ANN_MLP::SIGMOID_SYM, 1.0, 1.0);
    net->train(cv::ml::TrainData::create(inputs, cv::ml::ROW_SAMPLE, group_targets),
               cv::ml::ANN_MLP::NO_INPUT_SCALE | cv::ml::ANN_MLP::NO_OUTPUT_SCALE);
    nets_.push_back(net);
  }
  return epochs;
}

std::vector<Pose2> MlpModel::predict(const std::vector<MarkerSample>& samples) const {
  std::vector<Pose2> out;
  if (samples.empty() || nets_.empty()) return out;
  cv::Mat inputs = features(samples);
  for (int r = 0; r < inputs.rows; ++r) inputs.row(r) = (inputs.row(r) - input_mean_).mul(input_scale_);
  cv::Mat outputs(inputs.rows, 4, CV_32F);
  const auto groups = outputGroups();
  for (size_t n = 0; n < nets_.size(); ++n) {
    cv::Mat result;
    nets_[n]->predict(inputs, result);
    for (size_t g = 0; g < groups[n].size(); ++g) result.col(static_cast<int>(g)).copyTo(outputs.col(groups[n][g]));
  }
  for (int r = 0; r < outputs.rows; ++r) outputs.row(r) = outputs.row(r) / output_scale_ + output_mid_;
  for (int i = 0; i < outputs.rows; ++i) {
    const float* row = outputs.ptr<float>(i);
    out.emplace_back(row[0], row[1], std::atan2(row[2], row[3]));
  }
  return out;
}

Pose2 MlpModel::predict(int id, const cv::Vec3d& rvec, const cv::Vec3d& tvec) const {
  const auto poses = predict(std::vector<MarkerSample>{{id, rvec, tvec, Pose2()}});
  return poses.empty() ? Pose2() : poses.front();
}

void MlpModel::save(const std::string& path_prefix) const {
  for (size_t n = 0; n < nets_.size(); ++n) nets_[n]->save(path_prefix + "." + std::to_string(n) + ".yml");
  cv::FileStorage scaling(path_prefix + ".scaling.yml", cv::FileStorage::WRITE);
  scaling << "input_mean" << input_mean_ << "input_scale" << input_scale_ << "output_mid" << output_mid_
          << "output_scale" << output_scale_;
}

void MlpModel::load(const std::string& path_prefix) {
  nets_.clear();
  for (size_t n = 0; n < outputGroups().size(); ++n) {
    nets_.push_back(cv::ml::ANN_MLP::load(path_prefix + "." + std::to_string(n) + ".yml"));
  }
  cv::FileStorage scaling(path_prefix + ".scaling.yml", cv::FileStorage::READ);
  scaling["input_mean"] >> input_mean_;
  scaling["input_scale"] >> input_scale_;
  scaling["output_mid"] >> output_mid_;
  scaling["output_scale"] >> output_scale_;
  if (input_mean_.cols != static_cast<int>(layout_.markers().size()) + 6 || output_mid_.cols != 4) {
    throw std::runtime_error("MLP model " + path_prefix + " does not match the field layout");
  }
}

PoseMetrics crossValidate(const FieldLayout& layout, const MlpOptions& options, const std::vector<MarkerSample>& samples,
                          int folds, uint64_t seed) {
  std::vector<size_t> order(samples.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937_64(seed));
  std::vector<Pose2> truth, predicted;
  for (int f = 0; f < folds; ++f) {
    std::vector<MarkerSample> train, test;
    for (size_t i = 0; i < order.size(); ++i) {
      (static_cast<int>(i % static_cast<size_t>(folds)) == f ? test : train).push_back(samples[order[i]]);
    }
    MlpModel model(layout, options);
    model.train(train);
    const auto poses = model.predict(test);
    for (size_t i = 0; i < test.size() && i < poses.size(); ++i) {
      truth.push_back(test[i].truth);
      predicted.push_back(poses[i]);
    }
  }
  return poseMetrics(truth, predicted);
}

MlpLocalizer::MlpLocalizer(const FieldLayout& layout, const MlpModel& model, AnalyticalOptions gating)
    : layout_(layout), model_(model), gating_(std::move(gating)) {}

LocalizationResult MlpLocalizer::localize(const std::vector<MarkerDetection>& markers) const {
  LocalizationResult result;
  if (markers.empty()) return result;
  std::vector<MarkerSample> samples;
  for (const auto& d : markers) {
    if (!d.known || !layout_.find(d.id)) {
      ++result.unknown_id;
    } else if (!d.pose_valid || d.viewing_angle_rad > degToRad(gating_.max_joint_viewing_angle_deg)) {
      ++result.grazing;
    } else {
      samples.push_back({d.id, d.rvec_camera_marker, d.tvec_camera_marker_m, Pose2()});
    }
  }
  if (samples.empty() || !model_.trained()) {
    result.status = LocalizationStatus::kNoUsableMarkers;
    return result;
  }
  const auto poses = model_.predict(samples);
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
  result.used = static_cast<int>(inliers.size());
  result.covariance = Eigen::Vector3d(1e-4, 1e-4, 3e-3).asDiagonal() * (1.0 / static_cast<double>(inliers.size()));
  result.status = LocalizationStatus::kOk;
  return result;
}

}  // namespace cairn::markers
