#pragma once

#include <deque>
#include <optional>
#include <vector>

#include "core/time.h"
#include "mapping/range_data.h"

namespace cairn::mapping {

struct TimedScan {
  Utime utime = 0;
  RangeData scan_base;
};

// Holds each scan until odometry covers its stamp, so that the mapper interpolates the
// prediction instead of holding the last odometry: logs and buses deliver a scan and its
// co-stamped odometry in either order (MIT CSAIL alternates). A scan waits at most
// `max_wait_s` of scan time (judged by the stamps of later scans, so offline runs are
// deterministic): if odometry stops, scans pass on after that wait and the mapper
// extrapolates. Before the first odometry message scans pass at once.
class ScanCollator {
 public:
  explicit ScanCollator(double max_wait_s) : max_wait_(secondsToUtime(max_wait_s)) {}

  // Each returns the scans now released, oldest first.
  std::vector<TimedScan> addOdometry(Utime utime);
  std::vector<TimedScan> addScan(Utime utime, RangeData scan_base);
  std::vector<TimedScan> flush();

  size_t pending() const { return pending_.size(); }

 private:
  std::vector<TimedScan> releaseWhile(bool (*ready)(const ScanCollator&, const TimedScan&));

  Utime max_wait_;
  std::optional<Utime> last_odometry_;
  Utime newest_scan_ = 0;
  std::deque<TimedScan> pending_;
};

}  // namespace cairn::mapping
