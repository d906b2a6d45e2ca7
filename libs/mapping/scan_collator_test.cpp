#include "mapping/scan_collator.h"

#include "testing/catch.h"

namespace cairn::mapping {
namespace {

std::vector<Utime> stamps(const std::vector<TimedScan>& scans) {
  std::vector<Utime> out;
  for (const auto& s : scans) out.push_back(s.utime);
  return out;
}

}  // namespace

TEST_CASE("a scan waits for the odometry that covers its stamp") {
  ScanCollator collator(0.5);
  CHECK(stamps(collator.addScan(100, {})) == std::vector<Utime>{100});  // no odometry yet
  CHECK(collator.addOdometry(100).empty());
  CHECK(collator.addScan(200, {}).empty());  // scan first, its odometry after (MIT CSAIL)
  CHECK(collator.pending() == 1);
  CHECK(stamps(collator.addOdometry(200)) == std::vector<Utime>{200});
  CHECK(collator.addOdometry(300).empty());
  CHECK(stamps(collator.addScan(300, {})) == std::vector<Utime>{300});  // odometry first
}

TEST_CASE("scans pass on in order once odometry has lagged longer than the wait") {
  ScanCollator collator(0.5);
  collator.addOdometry(0);
  CHECK(collator.addScan(100'000, {}).empty());
  CHECK(collator.addScan(400'000, {}).empty());
  CHECK(stamps(collator.addScan(700'000, {})) == std::vector<Utime>{100'000});
  CHECK(stamps(collator.addOdometry(450'000)) == std::vector<Utime>{400'000});
  CHECK(stamps(collator.flush()) == std::vector<Utime>{700'000});
  CHECK(collator.pending() == 0);
}

}  // namespace cairn::mapping
