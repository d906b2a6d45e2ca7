#include "eval/trajectory_lookup.h"

#include <algorithm>
#include <cstdlib>

namespace cairn::eval {

std::optional<Lookup> lookupFromName(const std::string& name) {
  if (name == "nearest") return Lookup::kNearest;
  if (name == "interpolate") return Lookup::kInterpolate;
  return std::nullopt;
}

const char* lookupName(Lookup mode) { return mode == Lookup::kNearest ? "nearest" : "interpolate"; }

std::optional<Pose2> poseAt(const io::Trajectory& trajectory, Utime utime, const LookupOptions& options) {
  if (trajectory.empty()) return std::nullopt;
  const auto after = std::lower_bound(trajectory.begin(), trajectory.end(), utime,
                                      [](const io::StampedPose& p, Utime t) { return p.utime < t; });
  const bool has_after = after != trajectory.end();
  const bool has_before = after != trajectory.begin();
  const auto before = has_before ? std::prev(after) : after;
  auto within = [&](const io::StampedPose& p) { return std::llabs(p.utime - utime) <= options.tolerance_us; };

  if (has_after && after->utime == utime) return after->pose;
  if (options.mode == Lookup::kNearest) {
    // On a tie the earlier pose wins.
    const io::StampedPose* best = nullptr;
    if (has_before) best = &*before;
    if (has_after && (!best || after->utime - utime < utime - best->utime)) best = &*after;
    if (best && within(*best)) return best->pose;
    return std::nullopt;
  }
  if (!has_before || !has_after || !within(*before) || !within(*after)) return std::nullopt;
  const double t = static_cast<double>(utime - before->utime) / static_cast<double>(after->utime - before->utime);
  return Pose2::interpolate(before->pose, after->pose, t);
}

io::Trajectory sampleAt(const io::Trajectory& source, const std::vector<Utime>& stamps, const LookupOptions& options,
                        size_t* missing) {
  io::Trajectory out;
  *missing = 0;
  for (Utime t : stamps) {
    if (const auto pose = poseAt(source, t, options)) {
      out.push_back({t, *pose});
    } else {
      ++*missing;
    }
  }
  return out;
}

}  // namespace cairn::eval
