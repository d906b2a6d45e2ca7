#pragma once

// Robot pose from the markers of one image. Every method sits behind MarkerLocalizer,
// so cairn's localizer can take any of them:
//   fused   per-marker robot poses (T_field_marker * T_marker_camera * T_camera_base),
//           weighted by distance and viewing angle, outliers rejected about the median;
//   pnp     one 6-DOF PnP over all corners of all known markers, seeded by `fused`;
//   planar  the same reprojection error minimised over the floor pose (x, y, yaw) only,
//           with markers whose corners do not fit rejected and the fit redone;
//   learned the learned models of the study (learned_model.h).

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/options.h"
#include "core/pose2.h"
#include "markers/camera_model.h"
#include "markers/field_layout.h"
#include "markers/marker_detector.h"

namespace cairn::markers {

enum class LocalizationStatus { kOk, kNoMarkers, kNoUsableMarkers, kAllOutliers, kNotConverged };
const char* toString(LocalizationStatus status);

struct LocalizationResult {
  LocalizationStatus status = LocalizationStatus::kNoMarkers;
  Pose2 T_field_base;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  int used = 0;
  int unknown_id = 0;
  int grazing = 0;   // seen too obliquely or too small to trust
  int outliers = 0;
  bool ok() const { return status == LocalizationStatus::kOk; }
};

struct AnalyticalOptions {
  std::string method = "planar";  // fused, pnp, planar
  double max_viewing_angle_deg = 70.0;        // for a marker's own pose (fused)
  double max_joint_viewing_angle_deg = 85.0;  // for its corners in pnp and planar
  double min_side_px = 12.0;
  double max_marker_reprojection_px = 3.0;
  double outlier_distance_m = 0.05;
  double outlier_yaw_deg = 10.0;
  double max_height_error_m = 0.03;  // a marker's pose must put the robot on the floor
  double max_tilt_deg = 10.0;
  double corner_sigma_px = 0.5;  // for the covariance of pnp and planar
  int planar_iterations = 15;
  template <class V> void visit(V& v) {
    v("method", method, options::OneOf{"fused", "pnp", "planar"});
    v("max_viewing_angle_deg", max_viewing_angle_deg, options::Range(0.0, 90.0));
    v("max_joint_viewing_angle_deg", max_joint_viewing_angle_deg, options::Range(0.0, 90.0));
    v("min_side_px", min_side_px, options::Range(0.0, 1000.0));
    v("max_marker_reprojection_px", max_marker_reprojection_px, options::Range(0.01, 100.0));
    v("outlier_distance_m", outlier_distance_m, options::Range(0.001, 100.0));
    v("outlier_yaw_deg", outlier_yaw_deg, options::Range(0.1, 180.0));
    v("max_height_error_m", max_height_error_m, options::Range(0.0001, 10.0));
    v("max_tilt_deg", max_tilt_deg, options::Range(0.01, 90.0));
    v("corner_sigma_px", corner_sigma_px, options::Range(0.01, 100.0));
    v("planar_iterations", planar_iterations, options::Range(1, 200));
  }
};

class MarkerLocalizer {
 public:
  virtual ~MarkerLocalizer() = default;
  virtual std::string name() const = 0;
  virtual LocalizationResult localize(const std::vector<MarkerDetection>& markers) const = 0;
};

class AnalyticalLocalizer : public MarkerLocalizer {
 public:
  AnalyticalLocalizer(const FieldLayout& layout, const CameraModel& camera, AnalyticalOptions options);
  std::string name() const override { return options_.method; }
  LocalizationResult localize(const std::vector<MarkerDetection>& markers) const override;

  // The robot pose that one marker's pose implies: of IPPE's two solutions, the one that
  // puts the robot flattest on the floor. False when neither does.
  bool poseFromMarker(const MarkerDetection& marker, Pose2* pose) const;

 private:
  struct Candidate {
    const MarkerDetection* detection;
    const MarkerSpec* spec;
    Pose2 pose;
    double weight;
    bool own_pose_ok;  // its own pose is trusted (fused); else only its corners are
  };
  std::vector<Candidate> usable(const std::vector<MarkerDetection>& markers, LocalizationResult* result) const;
  LocalizationResult fuse(std::vector<Candidate> candidates, LocalizationResult result) const;
  void jointPnp(const std::vector<Candidate>& candidates, LocalizationResult* result) const;
  void planar(std::vector<Candidate> candidates, LocalizationResult* result) const;
  // Gauss-Newton on the corners' reprojection error from `start`; returns the cost.
  double solvePlanar(const std::vector<Candidate>& candidates, Pose2* pose, Eigen::MatrixXd* J, Eigen::VectorXd* r) const;

  const FieldLayout& layout_;
  const CameraModel& camera_;
  AnalyticalOptions options_;
};

// Fuses planar poses with weights: weighted mean position, circular mean yaw.
Pose2 weightedMean(const std::vector<Pose2>& poses, const std::vector<double>& weights);

}  // namespace cairn::markers
