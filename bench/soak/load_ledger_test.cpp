// The soak's exact load accounting over a synthetic log: numbered load messages with some
// missing, one twice, one malformed and one never sent, among other traffic.

#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "bus/log_file.h"
#include "load_ledger.h"
#include "load_messages.h"
#include "soak_report.h"
#include "testing/catch.h"

namespace cairn::soak {
namespace {

const LoadChannelRow& row(const std::vector<LoadChannelRow>& rows, const std::string& channel) {
  for (const LoadChannelRow& r : rows) {
    if (r.channel == channel) return r;
  }
  FAIL("no row for " << channel);
  return rows.front();
}

void put(bus::LogWriter& log, const std::string& channel, int64_t n) {
  const std::vector<uint8_t> bytes = encodeLoad(channel, n, 1000 + n);
  log.write(1000 + n, channel, bytes.data(), bytes.size());
}

}  // namespace

TEST_CASE("the ledger lists exactly the numbers the log lacks, apart from those before the logger") {
  LoadLedger ledger;
  ledger.sent("A", 10);
  for (const int64_t n : {2, 3, 5, 5, 6, 9, 12, -1}) ledger.logged("A", n);
  ledger.sent("B", 4);  // nothing logged: all lost
  ledger.sent("C", 0);  // switched off: no row
  const auto rows = ledger.rows();
  REQUIRE(rows.size() == 2);
  const LoadChannelRow& a = row(rows, "A");
  CHECK(a.sent == 10);
  CHECK(a.before_logger == 2);  // 0 and 1
  CHECK(a.logged == 5);         // 2 3 5 6 9
  CHECK(a.duplicates == 1);
  CHECK(a.unknown == 2);        // 12 was never sent, -1 is not a number
  CHECK(a.lost == 3);           // 4, 7 and 8
  CHECK(a.gaps == std::vector<SeqRange>{{4, 4}, {7, 8}});
  const LoadChannelRow& b = row(rows, "B");
  CHECK(b.lost == 4);
  CHECK(b.gaps == std::vector<SeqRange>{{0, 3}});
}

TEST_CASE("the soak report finds every numbered load message in a log and names the missing ones") {
  const std::string path = (std::filesystem::temp_directory_path() / ("cairn_soak_ledger_test_" + std::to_string(getpid()) + ".lcmlog")).string();
  {
    bus::LogWriter log(path);
    for (int64_t n = 0; n < 1000; ++n) {
      if (n != 17 && n != 500 && n != 501) put(log, kLoadTwist, n);
      if (n % 50 == 0 && n != 100) put(log, kLoadScan, n / 50);
      if (n % 200 == 0) put(log, kLoadGrid, n / 200);
      if (n == 300) put(log, kLoadTwist, 299);  // logged twice
      const uint8_t junk[3] = {1, 2, 3};
      if (n == 400) log.write(5000, kLoadScan, junk, sizeof junk);  // not a load message
      if (n % 10 == 0) log.write(2000 + n, "OTHER", junk, sizeof junk);
    }
  }
  const std::map<std::string, int64_t> sent{{kLoadTwist, 1000}, {kLoadScan, 20}, {kLoadGrid, 6}};
  const Report report = analyze(path, Live{}, sent, 0.0, 0, 10.0);
  std::remove(path.c_str());
  REQUIRE(report.load.size() == 3);
  const LoadChannelRow& twist = row(report.load, kLoadTwist);
  CHECK(twist.logged == 997);
  CHECK(twist.lost == 3);
  CHECK(twist.duplicates == 1);
  CHECK(twist.gaps == std::vector<SeqRange>{{17, 17}, {500, 501}});
  const LoadChannelRow& scan = row(report.load, kLoadScan);
  CHECK(scan.lost == 1);
  CHECK(scan.unknown == 1);
  CHECK(scan.gaps == std::vector<SeqRange>{{2, 2}});
  const LoadChannelRow& grid = row(report.load, kLoadGrid);
  CHECK(grid.logged == 5);
  CHECK(grid.lost == 1);  // the sixth was sent after the log ended
  CHECK(grid.gaps == std::vector<SeqRange>{{5, 5}});
  CHECK_FALSE(report.ok());
}

}  // namespace cairn::soak
