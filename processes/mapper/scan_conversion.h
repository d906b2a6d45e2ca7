#pragma once

#include "cairn/laser_scan_t.hpp"
#include "core/pose2.h"
#include "mapping/range_data.h"

namespace cairn::mapper {

struct ConversionCounts {
  int returns = 0;
  int misses = 0;   // no return within range: clears space along the beam
  int invalid = 0;  // NaN or negative: ignored
};

// A scan in the base frame: hits as returns, no-return beams (inf or beyond the range
// limit) as misses one metre along the beam (only their direction counts).
mapping::RangeData toRangeData(const cairn::laser_scan_t& scan, const Pose2& T_base_laser, ConversionCounts* counts);

}  // namespace cairn::mapper
