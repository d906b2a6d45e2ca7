#include "io/text_records.h"

#include "io/line_reader.h"
#include "io/tokens.h"

namespace cairn::io {

void forEachRecordLine(const std::string& path, Skips* skips, const RecordLineFn& fn) {
  LineReader lines(path);
  std::string line;
  while (lines.next(&line)) {
    const auto tokens = splitTokens(line);
    if (tokens.empty() || tokens[0][0] == '#') continue;
    fn(tokens, atLine(path, lines.lineNumber()));
  }
  if (!lines.error().empty()) skips->add("damaged gzip stream", lines.error());
}

}  // namespace cairn::io
