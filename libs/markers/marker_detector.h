#pragma once

// ArUco detection with corner refinement, and each known marker's pose in the camera
// from the calibration (IPPE for squares; of its two solutions the one with the lower
// reprojection error). Bad images give a status, never an exception.

#include <array>
#include <string>
#include <vector>

#include <opencv2/aruco.hpp>
#include <opencv2/core.hpp>

#include "core/options.h"
#include "markers/camera_model.h"
#include "markers/field_layout.h"

namespace cairn::markers {

struct DetectorOptions {
  std::string corner_refinement = "subpix";  // none, subpix, contour, apriltag
  int subpix_window_px = 5;
  double min_marker_perimeter_rate = 0.03;  // of the image's larger side
  template <class V> void visit(V& v) {
    v("corner_refinement", corner_refinement, options::OneOf{"none", "subpix", "contour", "apriltag"});
    v("subpix_window_px", subpix_window_px, options::Range(1, 50));
    v("min_marker_perimeter_rate", min_marker_perimeter_rate, options::Range(0.001, 4.0));
  }
};

struct MarkerDetection {
  int id = -1;
  bool known = false;  // in the field layout
  std::array<cv::Point2f, 4> corners_px{};
  bool pose_valid = false;
  cv::Vec3d rvec_camera_marker{0, 0, 0};
  cv::Vec3d tvec_camera_marker_m{0, 0, 0};
  double reprojection_error_px = 0.0;
  // IPPE's second solution: a square seen small or head-on is ambiguous, and only the
  // localizer, which knows the camera mount, can tell which one is right.
  bool has_alternative = false;
  cv::Vec3d rvec_alternative{0, 0, 0};
  cv::Vec3d tvec_alternative_m{0, 0, 0};
  double alternative_reprojection_error_px = 0.0;
  double viewing_angle_rad = 0.0;  // marker normal vs the ray back to the camera
  double distance_m = 0.0;
};

enum class DetectionStatus { kOk, kNoMarkers, kCorruptImage, kWrongSize };
const char* toString(DetectionStatus status);

struct DetectionResult {
  DetectionStatus status = DetectionStatus::kNoMarkers;
  std::vector<MarkerDetection> markers;
  int rejected_candidates = 0;
};

class MarkerDetector {
 public:
  MarkerDetector(const FieldLayout& layout, const CameraModel& camera, DetectorOptions options = {});

  DetectionResult detect(const cv::Mat& image) const;
  // The pose of one marker from its corners (exposed for tests and the learned models).
  void estimatePose(const MarkerSpec& marker, MarkerDetection* detection) const;

 private:
  const FieldLayout& layout_;
  const CameraModel& camera_;
  DetectorOptions options_;
  cv::Ptr<cv::aruco::Dictionary> dictionary_;
  cv::Ptr<cv::aruco::DetectorParameters> parameters_;
};

}  // namespace cairn::markers
