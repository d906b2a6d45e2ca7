#include "io/tum.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "io/plausibility.h"
#include "io/quaternion.h"
#include "io/text_records.h"
#include "io/time_line.h"
#include "io/tokens.h"

namespace cairn::io {

namespace {

// What is wrong with the values of a TUM line, or "" (absurd values, a quaternion that is
// not a rotation: its yaw would be noise).
std::string badPose(const std::vector<double>& v) {
  if (!plausibleStamp(v[0])) return "timestamp " + std::to_string(v[0]) + " s is not a time";
  for (int i = 1; i <= 3; ++i) {
    if (!plausibleCoordinate(v[static_cast<size_t>(i)])) return "coordinate beyond 1,000 km";
  }
  const double norm = std::sqrt(v[4] * v[4] + v[5] * v[5] + v[6] * v[6] + v[7] * v[7]);
  if (!(std::abs(norm - 1.0) <= 0.1)) return "quaternion of norm " + std::to_string(norm) + " is not a rotation";
  return "";
}

}  // namespace

TumReadResult readTum(const std::string& path) {
  TumReadResult result;
  std::vector<double> v;
  std::vector<int64_t> stamps;
  std::vector<std::string> places;
  forEachRecordLine(path, &result.skips, [&](const std::vector<std::string_view>& tokens, const std::string& where) {
    if (tokens.size() != 8 || !parseFiniteRange(tokens, 0, 8, &v)) {
      result.skips.add("bad TUM line", where, "expected 8 numbers 'timestamp tx ty tz qx qy qz qw'");
      return;
    }
    if (const std::string problem = badPose(v); !problem.empty()) return result.skips.add("bad TUM pose", where, problem);
    stamps.push_back(secondsToUtime(v[0]));
    places.push_back(where);
    result.trajectory.push_back({stamps.back(), Pose2(v[1], v[2], yawFromQuaternion(v[4], v[5], v[6], v[7]))});
  });
  // Stamps off the file's time line are dropped, each alone.
  const std::vector<size_t> line = longestNonDecreasing(stamps);
  Trajectory kept;
  kept.reserve(line.size());
  size_t next = 0;
  for (size_t i = 0; i < stamps.size(); ++i) {
    if (next < line.size() && line[next] == i) {
      kept.push_back(result.trajectory[i]);
      ++next;
    } else {
      result.skips.add("non-monotonic timestamp", places[i]);
    }
  }
  result.trajectory = std::move(kept);
  return result;
}

void writeTum(const std::string& path, const Trajectory& trajectory) {
  std::FILE* file = std::fopen(path.c_str(), "w");
  if (!file) throw std::runtime_error(path + ": cannot write");
  std::fprintf(file, "# timestamp tx ty tz qx qy qz qw\n");
  for (const auto& [utime, pose] : trajectory) {
    const long long seconds = utime / 1000000;
    const long long micros = utime % 1000000;
    std::fprintf(file, "%s%lld.%06lld %.17g %.17g 0 0 0 %.17g %.17g\n", utime < 0 ? "-" : "", std::llabs(seconds),
                 std::llabs(micros), pose.x(), pose.y(), std::sin(pose.yaw() / 2), std::cos(pose.yaw() / 2));
  }
  const bool ok = std::fclose(file) == 0;
  if (!ok) throw std::runtime_error(path + ": write failed");
}

}  // namespace cairn::io
