#include "markers/marker_detector.h"

#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "markers/aruco_dictionary.h"

namespace cairn::markers {

const char* toString(DetectionStatus status) {
  switch (status) {
    case DetectionStatus::kOk: return "ok";
    case DetectionStatus::kNoMarkers: return "no_markers";
    case DetectionStatus::kCorruptImage: return "corrupt_image";
    case DetectionStatus::kWrongSize: return "wrong_size";
  }
  return "unknown";
}

MarkerDetector::MarkerDetector(const FieldLayout& layout, const CameraModel& camera, DetectorOptions options)
    : layout_(layout),
      camera_(camera),
      options_(std::move(options)),
      dictionary_(makeDictionary(layout.options().dictionary)),
      parameters_(cv::aruco::DetectorParameters::create()) {
  const std::string& refine = options_.corner_refinement;
  parameters_->cornerRefinementMethod = refine == "subpix"    ? cv::aruco::CORNER_REFINE_SUBPIX
                                        : refine == "contour" ? cv::aruco::CORNER_REFINE_CONTOUR
                                        : refine == "apriltag" ? cv::aruco::CORNER_REFINE_APRILTAG
                                                               : cv::aruco::CORNER_REFINE_NONE;
  parameters_->cornerRefinementWinSize = options_.subpix_window_px;
  parameters_->cornerRefinementMinAccuracy = 0.01;
  parameters_->cornerRefinementMaxIterations = 50;
  parameters_->minMarkerPerimeterRate = options_.min_marker_perimeter_rate;
}

DetectionResult MarkerDetector::detect(const cv::Mat& image) const {
  DetectionResult result;
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3)) {
    result.status = DetectionStatus::kCorruptImage;
    return result;
  }
  if (image.size() != camera_.size()) {
    result.status = DetectionStatus::kWrongSize;
    return result;
  }
  cv::Mat grey = image;
  if (image.channels() == 3) cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);

  std::vector<std::vector<cv::Point2f>> corners, rejected;
  std::vector<int> ids;
  try {
    cv::aruco::detectMarkers(grey, dictionary_, corners, ids, parameters_, rejected);
  } catch (const cv::Exception&) {
    result.status = DetectionStatus::kCorruptImage;
    return result;
  }
  result.rejected_candidates = static_cast<int>(rejected.size());
  for (size_t i = 0; i < ids.size(); ++i) {
    MarkerDetection detection;
    detection.id = ids[i];
    for (int k = 0; k < 4; ++k) detection.corners_px[static_cast<size_t>(k)] = corners[i][static_cast<size_t>(k)];
    if (const MarkerSpec* marker = layout_.find(ids[i])) {
      detection.known = true;
      estimatePose(*marker, &detection);
    }
    result.markers.push_back(detection);
  }
  result.status = result.markers.empty() ? DetectionStatus::kNoMarkers : DetectionStatus::kOk;
  return result;
}

void MarkerDetector::estimatePose(const MarkerSpec& marker, MarkerDetection* detection) const {
  std::vector<cv::Point3d> object;
  for (const auto& corner : markerCorners(marker.size_m)) object.emplace_back(corner.x(), corner.y(), corner.z());
  std::vector<cv::Point2d> image(detection->corners_px.begin(), detection->corners_px.end());
  std::vector<cv::Mat> rvecs, tvecs;
  cv::Mat errors;
  int solutions = 0;
  try {
    solutions = cv::solvePnPGeneric(object, image, camera_.K(), camera_.distortion(), rvecs, tvecs, false,
                                    cv::SOLVEPNP_IPPE_SQUARE, cv::noArray(), cv::noArray(), errors);
  } catch (const cv::Exception&) {
    solutions = 0;
  }
  if (solutions <= 0) return;
  int best = 0;
  for (int s = 1; s < solutions; ++s) {
    if (errors.at<double>(s) < errors.at<double>(best)) best = s;
  }
  const cv::Vec3d rvec(rvecs[static_cast<size_t>(best)]), tvec(tvecs[static_cast<size_t>(best)]);
  if (!std::isfinite(rvec[0] + rvec[1] + rvec[2] + tvec[0] + tvec[1] + tvec[2]) || tvec[2] <= 0.0) return;
  detection->pose_valid = true;
  detection->rvec_camera_marker = rvec;
  detection->tvec_camera_marker_m = tvec;
  detection->reprojection_error_px = errors.at<double>(best);
  if (solutions == 2) {
    const int other = 1 - best;
    detection->has_alternative = true;
    detection->rvec_alternative = cv::Vec3d(rvecs[static_cast<size_t>(other)]);
    detection->tvec_alternative_m = cv::Vec3d(tvecs[static_cast<size_t>(other)]);
    detection->alternative_reprojection_error_px = errors.at<double>(other);
  }
  const Eigen::Isometry3d T = fromRvecTvec(rvec, tvec);
  const Eigen::Vector3d normal = T.linear().col(2), to_camera = -T.translation().normalized();
  detection->viewing_angle_rad = std::acos(std::clamp(normal.dot(to_camera), -1.0, 1.0));
  detection->distance_m = T.translation().norm();
}

}  // namespace cairn::markers
