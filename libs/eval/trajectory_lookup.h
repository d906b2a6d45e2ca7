#pragma once

// Poses of a trajectory at given stamps, never beyond a stated tolerance:
//   kNearest      the pose with the nearest stamp, if it is within the tolerance;
//   kInterpolate  geodesic interpolation between the two poses around the stamp, only
//                 if both are within the tolerance (an exact stamp needs no neighbour).
// A stamp with no pose within the tolerance has no pose (counted as missing by callers).

#include <optional>
#include <string>

#include "core/time.h"
#include "io/stamped_pose.h"

namespace cairn::eval {

enum class Lookup { kNearest, kInterpolate };

struct LookupOptions {
  Lookup mode = Lookup::kNearest;
  Utime tolerance_us = 1000;
};

std::optional<Lookup> lookupFromName(const std::string& name);  // "nearest", "interpolate"
const char* lookupName(Lookup mode);

// `trajectory` must be sorted by stamp (readers and exporters keep it so).
std::optional<Pose2> poseAt(const io::Trajectory& trajectory, Utime utime, const LookupOptions& options);

// The poses of `source` at each of `stamps`; stamps without a pose are left out and counted.
io::Trajectory sampleAt(const io::Trajectory& source, const std::vector<Utime>& stamps, const LookupOptions& options,
                        size_t* missing);

}  // namespace cairn::eval
