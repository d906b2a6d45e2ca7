#pragma once

// Reads the Mines ParisTech / BreezySLAM .dat log: one scan per line, field 0 the time
// in microseconds, fields 2 and 3 the left and right wheel encoder ticks, fields
// 24..(24 + num_beams - 1) the ranges in millimetres (0 = no return).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/time.h"
#include "io/line_reader.h"
#include "io/skips.h"

namespace cairn::io {

struct MinesRecord {
  Utime utime = 0;
  int64_t left_ticks = 0;
  int64_t right_ticks = 0;
  std::vector<double> ranges_mm;
};

class MinesReader {
 public:
  static constexpr size_t kNumBeams = 682;
  static constexpr size_t kFirstRangeField = 24;

  // Throws std::runtime_error naming the file when it cannot be opened.
  explicit MinesReader(const std::string& path);

  std::optional<MinesRecord> next();

  int64_t lineNumber() const { return lines_.lineNumber(); }
  int64_t bytesRead() const { return lines_.bytesRead(); }
  int64_t fileSize() const { return lines_.fileSize(); }
  const Skips& skips() const { return skips_; }

 private:
  std::optional<MinesRecord> parse(const std::string& line, std::string* error) const;

  LineReader lines_;
  Skips skips_;
};

}  // namespace cairn::io
