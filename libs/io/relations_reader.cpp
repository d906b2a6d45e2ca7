#include "io/relations_reader.h"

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
    result.relations.push_back({secondsToUtime(v[0]), secondsToUtime(v[1]), Pose2(v[2], v[3], v[7])});
  });
  return result;
}

}  // namespace cairn::io
