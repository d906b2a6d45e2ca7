#include "io/relations_reader.h"

#include "io/plausibility.h"
#include "io/text_records.h"
#include "io/tokens.h"

namespace cairn::io {

RelationsReadResult readRelations(const std::string& path) {
  RelationsReadResult result;
  std::vector<double> v;
  forEachRecordLine(path, &result.skips, [&](const std::vector<std::string_view>& tokens, const std::string& where) {
    if (tokens.size() != 8 || !parseFiniteRange(tokens, 0, 8, &v)) {
      result.skips.add("bad relation line", where, "expected 8 numbers 't1 t2 x y z roll pitch yaw'");
      return;
    }
    const bool plausible = plausibleStamp(v[0]) && plausibleStamp(v[1]) && plausibleCoordinate(v[2]) &&
                           plausibleCoordinate(v[3]) && plausibleCoordinate(v[4]) && plausibleAngle(v[5]) &&
                           plausibleAngle(v[6]) && plausibleAngle(v[7]);
    if (!plausible) return result.skips.add("bad relation values", where, "a stamp, coordinate or angle out of any range");
    result.relations.push_back({secondsToUtime(v[0]), secondsToUtime(v[1]), Pose2(v[2], v[3], v[7])});
  });
  return result;
}

}  // namespace cairn::io
