#include "markers/localization.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <opencv2/calib3d.hpp>

#include "core/angles.h"

namespace cairn::markers {
namespace {

double weightedMedian(std::vector<std::pair<double, double>> values) {
  std::sort(values.begin(), values.end());
  double total = 0.0;
  for (const auto& v : values) total += v.second;
  double acc = 0.0;
  for (const auto& v : values) {
    acc += v.second;
    if (acc >= total / 2.0) return v.first;
  }
  return values.back().first;
}

double minSide(const MarkerDetection& d) {
  double side = 1e9;
  for (size_t k = 0; k < 4; ++k) side = std::min(side, static_cast<double>(cv::norm(d.corners_px[k] - d.corners_px[(k + 1) % 4])));
  return side;
}

}  // namespace

const char* toString(LocalizationStatus status) {
  switch (status) {
    case LocalizationStatus::kOk: return "ok";
    case LocalizationStatus::kNoMarkers: return "no_markers";
    case LocalizationStatus::kNoUsableMarkers: return "no_usable_markers";
    case LocalizationStatus::kAllOutliers: return "all_outliers";
    case LocalizationStatus::kNotConverged: return "not_converged";
  }
  return "unknown";
}

Pose2 weightedMean(const std::vector<Pose2>& poses, const std::vector<double>& weights) {
  double x = 0, y = 0, s = 0, c = 0, total = 0;
  for (size_t i = 0; i < poses.size(); ++i) {
    x += weights[i] * poses[i].x();
    y += weights[i] * poses[i].y();
    s += weights[i] * std::sin(poses[i].yaw());
    c += weights[i] * std::cos(poses[i].yaw());
    total += weights[i];
  }
  return Pose2(x / total, y / total, std::atan2(s, c));
}

AnalyticalLocalizer::AnalyticalLocalizer(const FieldLayout& layout, const CameraModel& camera, AnalyticalOptions options)
    : layout_(layout), camera_(camera), options_(std::move(options)) {}

bool AnalyticalLocalizer::poseFromMarker(const MarkerDetection& marker, Pose2* pose) const {
  const MarkerSpec* spec = layout_.find(marker.id);
  const Eigen::Isometry3d T_field_marker = layout_.T_field_marker(*spec);
  const Eigen::Isometry3d T_camera_base = camera_.T_base_camera().inverse();
  double best_score = 1e18;
  auto consider = [&](const cv::Vec3d& rvec, const cv::Vec3d& tvec) {
    const Eigen::Isometry3d T_field_base =
        T_field_marker * fromRvecTvec(rvec, tvec).inverse() * T_camera_base;
    const double height = std::abs(T_field_base.translation().z());
    const double tilt = std::acos(std::clamp(T_field_base.linear()(2, 2), -1.0, 1.0));
    if (height > options_.max_height_error_m || tilt > degToRad(options_.max_tilt_deg)) return;
    const double score = height / options_.max_height_error_m + tilt / degToRad(options_.max_tilt_deg);
    if (score < best_score) {
      best_score = score;
      *pose = toPose2(T_field_base);
    }
  };
  consider(marker.rvec_camera_marker, marker.tvec_camera_marker_m);
  if (marker.has_alternative) consider(marker.rvec_alternative, marker.tvec_alternative_m);
  return best_score < 1e18;
}

std::vector<AnalyticalLocalizer::Candidate> AnalyticalLocalizer::usable(const std::vector<MarkerDetection>& markers,
                                                                         LocalizationResult* result) const {
  std::vector<Candidate> out;
  const bool joint = options_.method != "fused";
  const double max_angle = degToRad(options_.max_viewing_angle_deg);
  const double max_joint_angle = degToRad(options_.max_joint_viewing_angle_deg);
  for (const auto& d : markers) {
    const MarkerSpec* spec = d.known ? layout_.find(d.id) : nullptr;
    if (!spec) {
      ++result->unknown_id;
      continue;
    }
    const bool seen_well = d.pose_valid && minSide(d) >= options_.min_side_px &&
                           d.reprojection_error_px <= options_.max_marker_reprojection_px;
    if (!seen_well || d.viewing_angle_rad > (joint ? max_joint_angle : max_angle)) {
      ++result->grazing;
      continue;
    }
    Pose2 pose;
    bool own_pose_ok = d.viewing_angle_rad <= max_angle && poseFromMarker(d, &pose);
    if (!own_pose_ok) {
      if (!joint) {
        ++result->outliers;
        continue;
      }
      pose = camera_.baseFromCamera(layout_.T_field_marker(*spec) *
                                    fromRvecTvec(d.rvec_camera_marker, d.tvec_camera_marker_m).inverse());
    }
    const double weight = std::max(std::cos(d.viewing_angle_rad), 0.05) / std::pow(std::max(d.distance_m, 0.05), 2);
    out.push_back({&d, spec, pose, weight, own_pose_ok});
  }
  return out;
}

LocalizationResult AnalyticalLocalizer::localize(const std::vector<MarkerDetection>& markers) const {
  LocalizationResult result;
  if (markers.empty()) return result;
  std::vector<Candidate> candidates = usable(markers, &result);
  if (candidates.empty()) {
    result.status = result.outliers > 0 ? LocalizationStatus::kAllOutliers : LocalizationStatus::kNoUsableMarkers;
    return result;
  }
  std::vector<Candidate> trusted;
  for (const auto& c : candidates) {
    if (c.own_pose_ok) trusted.push_back(c);
  }
  if (trusted.empty()) {
    // Only oblique markers: start the joint fit from their own (rougher) poses.
    for (auto c : candidates) trusted.push_back(c);
  }
  result = fuse(std::move(trusted), result);
  if (!result.ok()) return result;
  if (options_.method == "pnp") jointPnp(candidates, &result);
  if (options_.method == "planar") planar(candidates, &result);
  return result;
}

LocalizationResult AnalyticalLocalizer::fuse(std::vector<Candidate> candidates, LocalizationResult result) const {
  std::vector<std::pair<double, double>> xs, ys, ss, cs;
  for (const auto& c : candidates) {
    xs.emplace_back(c.pose.x(), c.weight);
    ys.emplace_back(c.pose.y(), c.weight);
    ss.emplace_back(std::sin(c.pose.yaw()), c.weight);
    cs.emplace_back(std::cos(c.pose.yaw()), c.weight);
  }
  const Pose2 median(weightedMedian(xs), weightedMedian(ys), std::atan2(weightedMedian(ss), weightedMedian(cs)));
  std::vector<Candidate> inliers;
  for (const auto& c : candidates) {
    const bool far = (c.pose.translation() - median.translation()).norm() > options_.outlier_distance_m;
    const bool turned = std::abs(angleDiff(c.pose.yaw(), median.yaw())) > degToRad(options_.outlier_yaw_deg);
    if (far || turned) {
      ++result.outliers;
    } else {
      inliers.push_back(c);
    }
  }
  if (inliers.empty()) {
    result.status = LocalizationStatus::kAllOutliers;
    return result;
  }
  std::vector<Pose2> poses;
  std::vector<double> weights;
  double total = 0.0;
  for (const auto& c : inliers) {
    poses.push_back(c.pose);
    weights.push_back(c.weight);
    total += c.weight;
  }
  result.T_field_base = weightedMean(poses, weights);
  result.used = static_cast<int>(inliers.size());
  // A single marker at 0.3 m head-on is good to about a centimetre and a degree.
  const double scale = 1.0 / (total * 0.09);
  result.covariance = Eigen::Vector3d(1e-4 * scale, 1e-4 * scale, 3e-4 * scale).asDiagonal();
  result.status = LocalizationStatus::kOk;
  return result;
}

void AnalyticalLocalizer::jointPnp(const std::vector<Candidate>& candidates, LocalizationResult* result) const {
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (const auto& c : candidates) {
    const auto corners = layout_.cornersInField(*c.spec);
    for (size_t k = 0; k < 4; ++k) {
      object.emplace_back(corners[k].x(), corners[k].y(), corners[k].z());
      image.emplace_back(c.detection->corners_px[k]);
    }
  }
  cv::Vec3d rvec, tvec;
  toRvecTvec(camera_.T_field_camera(result->T_field_base).inverse(), &rvec, &tvec);
  bool ok = false;
  try {
    ok = cv::solvePnP(object, image, camera_.K(), camera_.distortion(), rvec, tvec, true, cv::SOLVEPNP_ITERATIVE);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok || !std::isfinite(tvec[0] + tvec[1] + tvec[2])) {
    result->status = LocalizationStatus::kNotConverged;
    return;
  }
  result->T_field_base = camera_.baseFromCamera(fromRvecTvec(rvec, tvec).inverse());
}

double AnalyticalLocalizer::solvePlanar(const std::vector<Candidate>& candidates, Pose2* pose, Eigen::MatrixXd* J,
                                        Eigen::VectorXd* r) const {
  // Gauss-Newton over (x, y, yaw) with numerical derivatives: a handful of corners, so
  // each iteration costs a few projections.
  auto residuals = [&](const Pose2& at) {
    const Eigen::Isometry3d T_camera_field = camera_.T_field_camera(at).inverse();
    std::vector<Eigen::Vector3d> points;
    for (const auto& c : candidates) {
      for (const auto& corner : layout_.cornersInField(*c.spec)) points.push_back(T_camera_field * corner);
    }
    const auto pixels = camera_.project(points);
    Eigen::VectorXd out(2 * static_cast<Eigen::Index>(pixels.size()));
    for (size_t i = 0; i < pixels.size(); ++i) {
      const cv::Point2f& seen = candidates[i / 4].detection->corners_px[i % 4];
      out(2 * static_cast<Eigen::Index>(i)) = pixels[i].x - seen.x;
      out(2 * static_cast<Eigen::Index>(i) + 1) = pixels[i].y - seen.y;
    }
    return out;
  };
  constexpr double kStep = 1e-6;
  for (int it = 0; it < options_.planar_iterations; ++it) {
    *r = residuals(*pose);
    if (!r->allFinite()) return 1e18;
    J->resize(r->size(), 3);
    const Eigen::Vector3d v = pose->vector();
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d d = kStep * Eigen::Vector3d::Unit(k);
      J->col(k) = (residuals(Pose2(v(0) + d(0), v(1) + d(1), v(2) + d(2))) -
                   residuals(Pose2(v(0) - d(0), v(1) - d(1), v(2) - d(2)))) / (2.0 * kStep);
    }
    const Eigen::Vector3d step =
        (J->transpose() * *J + 1e-9 * Eigen::Matrix3d::Identity()).ldlt().solve(-J->transpose() * *r);
    if (!step.allFinite()) return 1e18;
    *pose = Pose2(v(0) + step(0), v(1) + step(1), v(2) + step(2));
    if (step.head<2>().norm() < 1e-8 && std::abs(step(2)) < 1e-8) break;
  }
  *r = residuals(*pose);
  return r->allFinite() ? r->squaredNorm() : 1e18;
}

void AnalyticalLocalizer::planar(std::vector<Candidate> candidates, LocalizationResult* result) const {
  while (true) {
    // From the fused pose and from each marker's own: one of them starts in the right basin.
    std::vector<Pose2> starts = {result->T_field_base};
    for (size_t i = 0; i < candidates.size() && i < 4; ++i) starts.push_back(candidates[i].pose);
    Pose2 best_pose;
    Eigen::MatrixXd J, best_J;
    Eigen::VectorXd r, best_r;
    double best_cost = 1e18;
    for (const Pose2& start : starts) {
      Pose2 pose = start;
      const double cost = solvePlanar(candidates, &pose, &J, &r);
      if (cost < best_cost) {
        best_cost = cost;
        best_pose = pose;
        best_J = J;
        best_r = r;
      }
    }
    if (best_cost >= 1e18) {
      result->status = LocalizationStatus::kNotConverged;
      return;
    }
    result->T_field_base = best_pose;
    result->covariance = options_.corner_sigma_px * options_.corner_sigma_px *
                         (best_J.transpose() * best_J + 1e-12 * Eigen::Matrix3d::Identity()).inverse();
    result->used = static_cast<int>(candidates.size());
    // The marker whose corners fit worst (a wrong id, a bad refinement) goes, and the
    // fit is redone, until every marker fits.
    size_t worst = 0;
    double worst_rms = -1.0;
    for (size_t m = 0; m < candidates.size(); ++m) {
      const double rms = best_r.segment(8 * static_cast<Eigen::Index>(m), 8).norm() / 2.0;
      if (rms > worst_rms) worst_rms = rms, worst = m;
    }
    if (worst_rms <= options_.max_marker_reprojection_px) return;
    ++result->outliers;
    if (candidates.size() == 1) {
      result->status = LocalizationStatus::kAllOutliers;
      return;
    }
    candidates.erase(candidates.begin() + static_cast<long>(worst));
  }
}

}  // namespace cairn::markers
