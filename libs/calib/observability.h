#pragma once

// Where SLAM's translation is a measurement and where it is the odometry prior. In a
// corridor whose walls are all parallel (a 4 m lidar between door gaps) the scans do not
// constrain the motion along it; the mapper then follows the odometry it was given, and a
// residual against that stretch measures the prior, not the robot: fed back, a wheel or
// slip effect "confirms" itself pass after pass. Per scan, the surfaces' normals say how
// many points constrain the weakest direction (sum over points of (n . v_weak)^2); a window
// with too many such scans keeps its heading residual and drops its translation.

#include <vector>

#include "calib/windows.h"
#include "core/laser_scan.h"

namespace cairn::calib {

// For each scan: the number of points (weighted by the squared cosine of their surface
// normal with it) constraining the direction the scan constrains least.
std::vector<double> weakDirectionPoints(const std::vector<LaserScan>& scans);

// Marks the windows in which more than max_unconstrained_fraction of the scans (by their
// times in seconds since the epoch, `scan_times_s`) have fewer than min_points on their
// weakest direction.
void markUnconstrainedTranslation(std::vector<Window>* windows, const std::vector<double>& scan_times_s,
                                  const std::vector<double>& weak_points, double min_points,
                                  double max_unconstrained_fraction);

}  // namespace cairn::calib
