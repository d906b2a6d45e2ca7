#include "io/tum.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "io/quaternion.h"
#include "io/text_records.h"
#include "io/tokens.h"

namespace cairn::io {

TumReadResult readTum(const std::string& path) {
  TumReadResult result;
  std::vector<double> v;
  forEachRecordLine(path, &result.skips, [&](const std::vector<std::string_view>& tokens, const std::string& where) {
    if (tokens.size() != 8 || !parseFiniteRange(tokens, 0, 8, &v)) {
      result.skips.add("bad TUM line", where, "expected 8 numbers 'timestamp tx ty tz qx qy qz qw'");
      return;
    }
    const Utime utime = secondsToUtime(v[0]);
    if (!result.trajectory.empty() && utime < result.trajectory.back().utime) {
      result.skips.add("non-monotonic timestamp", where);
      return;
    }
    result.trajectory.push_back({utime, Pose2(v[1], v[2], yawFromQuaternion(v[4], v[5], v[6], v[7]))});
  });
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
