#include "io/relations_reader.h"

#include "io/line_reader.h"
#include "io/tokens.h"

namespace cairn::io {

RelationsReadResult readRelations(const std::string& path) {
  RelationsReadResult result;
  LineReader lines(path);
  std::string line;
  std::vector<double> v;
  while (lines.next(&line)) {
    const auto tokens = splitTokens(line);
    if (tokens.empty() || tokens[0][0] == '#') continue;
    if (tokens.size() != 8 || !parseFiniteRange(tokens, 0, 8, &v)) {
      result.skips.add("bad relation line", atLine(path, lines.lineNumber()) +
                                                ": expected 8 numbers 't1 t2 x y z roll pitch yaw'");
      continue;
    }
    result.relations.push_back({secondsToUtime(v[0]), secondsToUtime(v[1]), Pose2(v[2], v[3], v[7])});
  }
  if (!lines.error().empty()) result.skips.add("damaged gzip stream", lines.error());
  return result;
}

}  // namespace cairn::io
