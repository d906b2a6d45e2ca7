#include "mapping/scan_collator.h"

namespace cairn::mapping {

std::vector<TimedScan> ScanCollator::releaseWhile(bool (*ready)(const ScanCollator&, const TimedScan&)) {
  std::vector<TimedScan> released;
  while (!pending_.empty() && ready(*this, pending_.front())) {
    released.push_back(std::move(pending_.front()));
    pending_.pop_front();
  }
  return released;
}

std::vector<TimedScan> ScanCollator::addOdometry(Utime utime) {
  if (!last_odometry_ || utime > *last_odometry_) last_odometry_ = utime;
  return releaseWhile([](const ScanCollator& c, const TimedScan& s) { return s.utime <= *c.last_odometry_; });
}

std::vector<TimedScan> ScanCollator::addScan(Utime utime, RangeData scan_base) {
  newest_scan_ = std::max(newest_scan_, utime);
  pending_.push_back({utime, std::move(scan_base)});
  return releaseWhile([](const ScanCollator& c, const TimedScan& s) {
    if (!c.last_odometry_) return true;  // no odometry on this bus (yet): nothing to wait for
    return s.utime <= *c.last_odometry_ || c.newest_scan_ - s.utime > c.max_wait_;
  });
}

std::vector<TimedScan> ScanCollator::flush() {
  return releaseWhile([](const ScanCollator&, const TimedScan&) { return true; });
}

}  // namespace cairn::mapping
