#pragma once

// Trajectories read from LCM logs, and the errors the fusion bench reports.

#include <string>
#include <vector>

#include "core/pose2.h"
#include "core/time.h"

namespace cairn::bench {

struct StampedPose {
  Utime utime;
  Pose2 pose;
};
using Track = std::vector<StampedPose>;

// pose2_stamped_t messages, or the pose of wheel_odometry_t messages, on channel.
Track readPoseTrack(const std::string& log, const std::string& channel);
Track readWheelOdometryTrack(const std::string& log, const std::string& channel);
// GPS fixes as x = east, y = north in metres from the first fix (yaw 0).
Track readGpsTrack(const std::string& log, const std::string& channel);

// The pose at utime, interpolated; false outside the track.
bool poseAt(const Track& track, Utime utime, Pose2* pose);

struct TrackErrors {
  double position_rmse_m = 0.0;
  double yaw_rmse_deg = 0.0;
  double final_position_error_m = 0.0;
  int samples = 0;
};

// Errors of an odom-frame estimate against ground truth, the estimate put on the
// truth at the estimate's first pose (dead-reckoning frames start anywhere).
TrackErrors errorsAgainstTruth(const Track& estimate, const Track& truth);
// Position error accumulated from t0 to t1: |truth increment - estimate increment|,
// both in the frame of their pose at t0; yaw likewise, in degrees.
struct Drift {
  double position_m = 0.0;
  double yaw_deg = 0.0;
};
Drift driftBetween(const Track& estimate, const Track& truth, Utime t0, Utime t1);
// Position RMSE of an estimate against a reference track (GPS) after the rigid 2D
// alignment that minimises it (estimate and reference frames differ).
double alignedPositionRmse(const Track& estimate, const Track& reference);

}  // namespace cairn::bench
