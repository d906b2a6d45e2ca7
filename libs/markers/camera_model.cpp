#include "markers/camera_model.h"

#include <cmath>
#include <limits>

#include <opencv2/calib3d.hpp>

namespace cairn::markers {

CameraModel::CameraModel(const CameraOptions& options)
    : options_(options),
      K_(options.fx_px, 0.0, options.cx_px, 0.0, options.fy_px, options.cy_px, 0.0, 0.0, 1.0),
      distortion_(cv::Mat(options.distortion, true).reshape(1, 1)) {
  // Optical axes in base_link before tilting: z forward, x right (-y), y down (-z).
  Eigen::Matrix3d R_level;
  R_level.col(0) = Eigen::Vector3d(0, -1, 0);
  R_level.col(1) = Eigen::Vector3d(0, 0, -1);
  R_level.col(2) = Eigen::Vector3d(1, 0, 0);
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(options.mount_yaw_rad, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(options.mount_pitch_down_rad, Eigen::Vector3d::UnitY()))
                                .toRotationMatrix() *
                            R_level;
  T_base_camera_.setIdentity();
  T_base_camera_.linear() = R;
  T_base_camera_.translation() = Eigen::Vector3d(options.mount_x_m, options.mount_y_m, options.mount_z_m);
}

Eigen::Isometry3d CameraModel::T_field_camera(const Pose2& T_field_base) const {
  return toIsometry(T_field_base) * T_base_camera_;
}

Pose2 CameraModel::baseFromCamera(const Eigen::Isometry3d& T_field_camera) const {
  return toPose2(T_field_camera * T_base_camera_.inverse());
}

std::vector<cv::Point2d> CameraModel::project(const std::vector<Eigen::Vector3d>& p_camera) const {
  std::vector<cv::Point2d> out(p_camera.size(), cv::Point2d(std::numeric_limits<double>::quiet_NaN(),
                                                            std::numeric_limits<double>::quiet_NaN()));
  std::vector<cv::Point3d> in_front;
  std::vector<size_t> index;
  for (size_t i = 0; i < p_camera.size(); ++i) {
    if (p_camera[i].z() <= 1e-6) continue;
    in_front.emplace_back(p_camera[i].x(), p_camera[i].y(), p_camera[i].z());
    index.push_back(i);
  }
  if (in_front.empty()) return out;
  std::vector<cv::Point2d> pixels;
  cv::projectPoints(in_front, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K_, distortion_, pixels);
  for (size_t k = 0; k < index.size(); ++k) out[index[k]] = pixels[k];
  return out;
}

Eigen::Isometry3d toIsometry(const Pose2& pose) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(pose.yaw(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(pose.x(), pose.y(), 0.0);
  return T;
}

Pose2 toPose2(const Eigen::Isometry3d& T) {
  const Eigen::Vector3d x_axis = T.linear().col(0);
  return Pose2(T.translation().x(), T.translation().y(), std::atan2(x_axis.y(), x_axis.x()));
}

Eigen::Isometry3d fromRvecTvec(const cv::Vec3d& rvec, const cv::Vec3d& tvec) {
  cv::Matx33d R;
  cv::Rodrigues(rvec, R);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T.linear()(r, c) = R(r, c);
    T.translation()(r) = tvec[r];
  }
  return T;
}

void toRvecTvec(const Eigen::Isometry3d& T, cv::Vec3d* rvec, cv::Vec3d* tvec) {
  cv::Matx33d R;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R(r, c) = T.linear()(r, c);
    (*tvec)[r] = T.translation()(r);
  }
  cv::Rodrigues(R, *rvec);
}

}  // namespace cairn::markers
