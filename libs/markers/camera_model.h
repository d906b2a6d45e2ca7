#pragma once

// A pinhole camera with OpenCV's (k1, k2, p1, p2, k3) distortion, mounted on the robot.
// Frames: base_link (x forward, y left, z up) and the optical frame "camera" (x right,
// y down, z forward). T_base_camera places the camera from its mount: position and a
// pitch that tilts it down towards the floor.

#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "core/options.h"
#include "core/pose2.h"

namespace cairn::markers {

struct CameraOptions {
  int width_px = 640;
  int height_px = 480;
  double fx_px = 600.0;
  double fy_px = 600.0;
  double cx_px = 320.0;
  double cy_px = 240.0;
  std::vector<double> distortion = {0.0, 0.0, 0.0, 0.0, 0.0};  // k1 k2 p1 p2 k3
  double mount_x_m = 0.0;
  double mount_y_m = 0.0;
  double mount_z_m = 0.1;
  double mount_pitch_down_rad = 0.5;
  double mount_yaw_rad = 0.0;
  template <class V> void visit(V& v) {
    v("width_px", width_px, options::Range(16, 10000));
    v("height_px", height_px, options::Range(16, 10000));
    v("fx_px", fx_px, options::Range(1.0, 1e5));
    v("fy_px", fy_px, options::Range(1.0, 1e5));
    v("cx_px", cx_px, options::Range(0.0, 1e4));
    v("cy_px", cy_px, options::Range(0.0, 1e4));
    v("distortion", distortion, options::Size(5));
    v("mount_x_m", mount_x_m, options::Range(-2.0, 2.0));
    v("mount_y_m", mount_y_m, options::Range(-2.0, 2.0));
    v("mount_z_m", mount_z_m, options::Range(0.0, 3.0));
    v("mount_pitch_down_rad", mount_pitch_down_rad, options::Range(-1.6, 1.6));
    v("mount_yaw_rad", mount_yaw_rad, options::Range(-3.2, 3.2));
  }
};

class CameraModel {
 public:
  explicit CameraModel(const CameraOptions& options);

  const CameraOptions& options() const { return options_; }
  cv::Size size() const { return {options_.width_px, options_.height_px}; }
  const cv::Matx33d& K() const { return K_; }
  const cv::Mat& distortion() const { return distortion_; }
  const Eigen::Isometry3d& T_base_camera() const { return T_base_camera_; }

  // The camera's pose in the field for a robot at T_field_base on the floor.
  Eigen::Isometry3d T_field_camera(const Pose2& T_field_base) const;
  // The robot's floor pose from a camera pose (the camera's mount taken off, then
  // projected onto the floor plane).
  Pose2 baseFromCamera(const Eigen::Isometry3d& T_field_camera) const;

  // Pixels (with distortion) of points in the camera frame; points behind it are not
  // projected and their entry is NaN.
  std::vector<cv::Point2d> project(const std::vector<Eigen::Vector3d>& p_camera) const;

 private:
  CameraOptions options_;
  cv::Matx33d K_;
  cv::Mat distortion_;
  Eigen::Isometry3d T_base_camera_;
};

// Robot floor pose as a 3D transform (z = 0, rotation about z).
Eigen::Isometry3d toIsometry(const Pose2& pose);
// Planar pose of a 3D transform: translation x, y and the yaw of its x axis.
Pose2 toPose2(const Eigen::Isometry3d& T);
// OpenCV's (rvec, tvec) and a transform.
Eigen::Isometry3d fromRvecTvec(const cv::Vec3d& rvec, const cv::Vec3d& tvec);
void toRvecTvec(const Eigen::Isometry3d& T, cv::Vec3d* rvec, cv::Vec3d* tvec);

}  // namespace cairn::markers
