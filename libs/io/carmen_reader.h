#pragma once

// Reads a CARMEN log (.clf, .log, gzip-compressed or not) record by record. Comment
// lines are ignored; lines of other types and lines that do not parse (too few fields,
// NaN, bad numbers) are skipped and counted with their line number.

#include <cstdint>
#include <optional>
#include <string>

#include "io/carmen_records.h"
#include "io/line_reader.h"
#include "io/skips.h"

namespace cairn::io {

struct CarmenReadOptions {
  // GMapping's *.gfs.log files follow each FLASER with an ODOM line that repeats its pose
  // and has uninitialised stamps; drop those (counted as "ODOM echo of FLASER").
  bool skip_pose_echo = true;
};

class CarmenReader {
 public:
  // Throws std::runtime_error naming the file when it cannot be opened.
  explicit CarmenReader(const std::string& path, CarmenReadOptions options = {});

  std::optional<CarmenRecord> next();

  int64_t lineNumber() const { return lines_.lineNumber(); }
  int64_t bytesRead() const { return lines_.bytesRead(); }
  int64_t fileSize() const { return lines_.fileSize(); }
  const Skips& skips() const { return skips_; }

 private:
  std::optional<CarmenRecord> parse(const std::string& line);
  bool isPoseEcho(const CarmenOdom& odom, const std::optional<Pose2>& previous_flaser) const;

  LineReader lines_;
  CarmenReadOptions options_;
  Skips skips_;
  std::optional<Pose2> previous_flaser_pose_;  // set only while the previous record was a FLASER
};

}  // namespace cairn::io
