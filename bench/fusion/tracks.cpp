#include "tracks.h"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>
#include <Eigen/SVD>

#include "bus/log_file.h"
#include "bus/msg_conversion.h"
#include "cairn/gps_fix_t.hpp"
#include "cairn/pose2_stamped_t.hpp"
#include "cairn/wheel_odometry_t.hpp"
#include "core/angles.h"
#include "fusion/enu.h"

namespace cairn::bench {
namespace {

template <class Msg, class Fn> Track readTrack(const std::string& log, const std::string& channel, Fn toPose) {
  bus::LogReader reader(log);
  Track track;
  while (auto event = reader.next()) {
    if (event->channel != channel) continue;
    Msg msg;
    if (msg.decode(event->data.data(), 0, static_cast<int>(event->data.size())) < 0) continue;
    track.push_back({msg.utime, toPose(msg)});
  }
  std::stable_sort(track.begin(), track.end(), [](const StampedPose& a, const StampedPose& b) { return a.utime < b.utime; });
  return track;
}

}  // namespace

Track readPoseTrack(const std::string& log, const std::string& channel) {
  return readTrack<cairn::pose2_stamped_t>(log, channel, [](const cairn::pose2_stamped_t& m) { return bus::fromMsg(m); });
}

Track readWheelOdometryTrack(const std::string& log, const std::string& channel) {
  return readTrack<cairn::wheel_odometry_t>(
      log, channel, [](const cairn::wheel_odometry_t& m) { return Pose2(m.x_m, m.y_m, m.yaw_rad); });
}

Track readGpsTrack(const std::string& log, const std::string& channel) {
  std::optional<fusion::EnuFrame> frame;
  return readTrack<cairn::gps_fix_t>(log, channel, [&frame](const cairn::gps_fix_t& m) {
    const fusion::Geodetic fix{m.latitude_deg, m.longitude_deg, m.altitude_m};
    if (!frame) frame.emplace(fix);
    const Eigen::Vector3d enu = frame->toEnu(fix);
    return Pose2(enu.x(), enu.y(), 0.0);
  });
}

bool poseAt(const Track& track, Utime utime, Pose2* pose) {
  const auto after = std::lower_bound(track.begin(), track.end(), utime,
                                      [](const StampedPose& p, Utime t) { return p.utime < t; });
  if (after == track.end() || (after == track.begin() && after->utime != utime)) return false;
  if (after->utime == utime) {
    *pose = after->pose;
    return true;
  }
  const auto before = after - 1;
  const double s = static_cast<double>(utime - before->utime) / static_cast<double>(after->utime - before->utime);
  *pose = Pose2::interpolate(before->pose, after->pose, s);
  return true;
}

TrackErrors errorsAgainstTruth(const Track& estimate, const Track& truth) {
  TrackErrors errors;
  Pose2 T_world_first;
  if (estimate.empty() || !poseAt(truth, estimate.front().utime, &T_world_first)) return errors;
  const Pose2 T_world_odom = T_world_first * estimate.front().pose.inverse();
  double position_sq = 0.0, yaw_sq = 0.0;
  for (const StampedPose& e : estimate) {
    Pose2 T_world_true;
    if (!poseAt(truth, e.utime, &T_world_true)) continue;
    const Pose2 T_world_estimate = T_world_odom * e.pose;
    const double d = (T_world_estimate.translation() - T_world_true.translation()).norm();
    position_sq += d * d;
    yaw_sq += std::pow(angleDiff(T_world_estimate.yaw(), T_world_true.yaw()), 2);
    errors.final_position_error_m = d;
    ++errors.samples;
  }
  if (errors.samples == 0) return errors;
  errors.position_rmse_m = std::sqrt(position_sq / errors.samples);
  errors.yaw_rmse_deg = radToDeg(std::sqrt(yaw_sq / errors.samples));
  return errors;
}

Drift driftBetween(const Track& estimate, const Track& truth, Utime t0, Utime t1) {
  Pose2 e0, e1, g0, g1;
  if (!poseAt(estimate, t0, &e0) || !poseAt(estimate, t1, &e1) || !poseAt(truth, t0, &g0) || !poseAt(truth, t1, &g1)) {
    return {NAN, NAN};
  }
  const Pose2 de = e0.between(e1), dg = g0.between(g1);
  return {(de.translation() - dg.translation()).norm(), radToDeg(std::abs(angleDiff(de.yaw(), dg.yaw())))};
}

double alignedPositionRmse(const Track& estimate, const Track& reference) {
  std::vector<Eigen::Vector2d> a, b;
  for (const StampedPose& r : reference) {
    Pose2 e;
    if (!poseAt(estimate, r.utime, &e)) continue;
    a.push_back(e.translation());
    b.push_back(r.pose.translation());
  }
  if (a.size() < 2) return NAN;
  Eigen::Vector2d mean_a = Eigen::Vector2d::Zero(), mean_b = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < a.size(); ++i) {
    mean_a += a[i];
    mean_b += b[i];
  }
  mean_a /= static_cast<double>(a.size());
  mean_b /= static_cast<double>(b.size());
  Eigen::Matrix2d cross = Eigen::Matrix2d::Zero();
  for (size_t i = 0; i < a.size(); ++i) cross += (b[i] - mean_b) * (a[i] - mean_a).transpose();
  // Kabsch: the rotation taking the estimate onto the reference.
  Eigen::JacobiSVD<Eigen::Matrix2d> svd(cross, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix2d R = svd.matrixU() * svd.matrixV().transpose();
  if (R.determinant() < 0) {
    Eigen::Matrix2d flip = Eigen::Matrix2d::Identity();
    flip(1, 1) = -1;
    R = svd.matrixU() * flip * svd.matrixV().transpose();
  }
  double sq = 0.0;
  for (size_t i = 0; i < a.size(); ++i) sq += (R * (a[i] - mean_a) + mean_b - b[i]).squaredNorm();
  return std::sqrt(sq / static_cast<double>(a.size()));
}

}  // namespace cairn::bench
