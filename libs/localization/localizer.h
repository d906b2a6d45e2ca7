#pragma once

// What every localizer offers (AMCL, scan-to-map): an initial pose or a global start,
// scans with the odometry pose at their stamp, and an estimate with covariance, the
// map->odom correction and a status. Bad input (NaN, outside the map, scans without
// valid beams) is rejected with a reason and counted; the last good pose is kept and
// marked stale.

#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "core/pose2.h"
#include "core/time.h"
#include "localization/scan_beams.h"

namespace cairn::localization {

enum class LocalizerState { kUninitialized, kGlobal, kTracking, kLost };
const char* toString(LocalizerState state);

struct LocalizationEstimate {
  bool valid = false;  // false until the localizer has a pose
  bool stale = false;  // the last scan could not be used: the pose is odometry-only
  Utime utime = 0;
  Pose2 T_map_base;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // over (x, y, yaw)
  Pose2 T_map_odom;
};

struct LocalizerStatus {
  LocalizerState state = LocalizerState::kUninitialized;
  bool lost = false;
  int num_particles = 0;
  double score = 0.0;  // AMCL: the best particle's per-beam likelihood (geometric mean); scan-to-map: mean map probability under the points
  int num_scans = 0;
  int num_updates = 0;  // scans that moved the filter (others gated by distance/angle)
  int num_bad_scans = 0;
  int num_rejected_initial_poses = 0;
  int num_recoveries = 0;  // times the pose was found again after being lost
  int64_t num_random_particles = 0;  // AMCL: particles injected by augmented MCL
  std::string last_problem;
};

class Localizer {
 public:
  virtual ~Localizer() = default;
  // False (state unchanged, counted) for a NaN pose or covariance, or a pose off the map's free space.
  virtual bool setInitialPose(const Pose2& T_map_base, const Eigen::Matrix3d& covariance) = 0;
  // Forgets the pose and searches the whole map.
  virtual void startGlobalLocalization() = 0;
  // One scan (base frame) with the odometry pose at its stamp. Returns true when the
  // estimate was updated from the scan.
  virtual bool addScan(Utime utime, const Pose2& T_odom_base, const ScanBeams& scan) = 0;
  virtual LocalizationEstimate estimate() const = 0;
  virtual LocalizerStatus status() const = 0;
  virtual const char* algorithm() const = 0;
};

// What every localizer does first with a scan: counts it, and refuses it (false) before
// initialisation or when it has no valid beams, marking the pose stale.
bool admitScan(const ScanBeams& scan, LocalizerStatus* status, LocalizationEstimate* estimate);

// The odometry motion since the last filter update is large enough to update again.
struct UpdateGate {
  double min_distance_m = 0.2;
  double min_angle_rad = 0.2;
  bool due(const Pose2& T_odom_last, const Pose2& T_odom_now) const;
};

// Checks an initial pose; on failure *problem says why.
bool checkInitialPose(const Pose2& T_map_base, const Eigen::Matrix3d& covariance, bool free_at_pose,
                      std::string* problem);

}  // namespace cairn::localization
