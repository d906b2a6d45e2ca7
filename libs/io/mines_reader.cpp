#include "io/mines_reader.h"

#include "io/tokens.h"

namespace cairn::io {

MinesReader::MinesReader(const std::string& path) : lines_(path) {}

std::optional<MinesRecord> MinesReader::next() {
  std::string line;
  while (lines_.next(&line)) {
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::string error;
    if (auto record = parse(line, &error)) return record;
    skips_.add("bad scan line", atLine(lines_.path(), lines_.lineNumber()), error);
  }
  if (!lines_.error().empty()) skips_.add("damaged gzip stream", lines_.error());
  return std::nullopt;
}

std::optional<MinesRecord> MinesReader::parse(const std::string& line, std::string* error) const {
  const auto tokens = splitTokens(line);
  if (tokens.size() < kFirstRangeField + kNumBeams) {
    *error = "too few fields: " + std::to_string(tokens.size()) + " < " + std::to_string(kFirstRangeField + kNumBeams);
    return std::nullopt;
  }
  MinesRecord record;
  const auto utime = parseInteger(tokens[0]);
  const auto left = parseInteger(tokens[2]);
  const auto right = parseInteger(tokens[3]);
  if (!utime || !left || !right) {
    *error = "bad timestamp or wheel ticks";
    return std::nullopt;
  }
  if (!parseFiniteRange(tokens, kFirstRangeField, kNumBeams, &record.ranges_mm)) {
    *error = "bad range (NaN or not a number)";
    return std::nullopt;
  }
  record.utime = *utime;
  record.left_ticks = *left;
  record.right_ticks = *right;
  return record;
}

}  // namespace cairn::io
