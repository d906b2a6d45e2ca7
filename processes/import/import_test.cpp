#include <string>

#include "bus/log_file.h"
#include "cairn/laser_scan_t.hpp"
#include "importers.h"
#include "io/test_support.h"
#include "testing/catch.h"

using namespace cairn;
using namespace cairn::import;

namespace {

void addTicks(ImportSink& sink, Utime utime, int line) {
  cairn::wheel_ticks_t ticks{};
  ticks.utime = utime;
  sink.add("WHEEL_TICKS", ticks, "test: line " + std::to_string(line));
}

int64_t messages(const ImportSink& sink, const std::string& channel) {
  const auto it = sink.channels().find(channel);
  return it == sink.channels().end() ? 0 : it->second.messages;
}

void importText(void (*importer)(const std::string&, const ImportSettings&, ImportSink&, Progress&),
                const std::string& name, const std::string& text, ImportSink& sink) {
  Progress progress(1);
  importer(io::testing::writeTempFile(name, text), ImportSettings{}, sink, progress);
  sink.finish();
}

std::string odomLine(double x, double stamp_s) {
  return "ODOM " + std::to_string(x) + " 0 0 0 0 0 " + std::to_string(stamp_s) + " host " + std::to_string(stamp_s) + "\n";
}

}  // namespace

TEST_CASE("one far-future stamp loses only its own message, not the rest of the channel") {
  ImportSink sink(1'000'000);
  const Utime far_future = 9'000'000'000'000'000;
  int line = 0;
  for (Utime t : {Utime{1'000'000}, Utime{2'000'000}, Utime{3'000'000}, far_future, Utime{4'000'000}, Utime{5'000'000}}) {
    addTicks(sink, t, ++line);
  }
  sink.finish();
  CHECK(messages(sink, "WHEEL_TICKS") == 5);
  CHECK(sink.skips().count("stamp out of order on WHEEL_TICKS") == 1);
  CHECK(sink.lastUtime() == 5'000'000);
}

TEST_CASE("a corrupt first stamp, far ahead or far back, loses only its own message") {
  for (Utime bad : {Utime{9'000'000'000'000'000}, Utime{-9'000'000'000'000}}) {
    ImportSink sink(1'000'000);
    addTicks(sink, bad, 1);
    for (int k = 0; k < 5; ++k) addTicks(sink, 2'000'000'000 + k * 100'000, 2 + k);
    sink.finish();
    CHECK(messages(sink, "WHEEL_TICKS") == 5);
    CHECK(sink.skips().total() == 1);
  }
}

TEST_CASE("stamps late within the reorder window are kept and counted as reordered, older ones dropped") {
  ImportSink sink(1'000'000);
  int line = 0;
  for (Utime t : {Utime{10'000'000}, Utime{11'000'000}, Utime{10'500'000}, Utime{12'000'000}, Utime{5'000'000},
                  Utime{13'000'000}}) {
    addTicks(sink, t, ++line);
  }
  sink.finish();
  CHECK(messages(sink, "WHEEL_TICKS") == 5);
  CHECK(sink.channels().at("WHEEL_TICKS").reordered == 1);
  CHECK(sink.channels().at("WHEEL_TICKS").max_reorder_us == 500'000);
  CHECK(sink.skips().count("stamp out of order on WHEEL_TICKS") == 1);
}

TEST_CASE("cairn-import of a CARMEN log with one corrupt stamp imports every other line") {
  std::string log;
  for (int k = 0; k < 10; ++k) log += odomLine(0.1 * k, k == 3 ? 4e9 : 1000.0 + 0.1 * k);
  ImportSink sink;
  importText(importCarmen, "corrupt_stamp.clf", log, sink);
  CHECK(messages(sink, "ODOM_WHEEL") == 9);
  CHECK(sink.skips().count("stamp out of order on ODOM_WHEEL") == 1);
  REQUIRE_FALSE(sink.skips().examples().empty());
  CHECK(sink.skips().examples()[0].find("corrupt_stamp.clf: line 4") != std::string::npos);
}

TEST_CASE("implausible odometry, ranges and stamps are dropped and counted, never imported") {
  std::string log;
  for (int k = 0; k < 6; ++k) log += odomLine(0.1 * k, 1000.0 + 0.1 * k);
  log += "ODOM 1e308 0 0 0 0 0 1000.65 host 1000.65\n";                            // 1e308 m from the origin
  log += "ODOM 0 0 0 0 0 0 1e300 host 1e300\n";                                    // stamp beyond the year 2286
  log += "FLASER 3 1.0 1e308 2.0 0 0 0 0 0 0 1000.05 host 1000.05\n";              // a 1e308 m range
  log += "FLASER 3 1.0 2.0 3.0 0 0 0 0 0 0 1000.15 host 1000.15\n";
  ImportSink sink;
  importText(importCarmen, "implausible.clf", log, sink);
  CHECK(messages(sink, "ODOM_WHEEL") == 6);
  CHECK(messages(sink, "LIDAR_SCAN") == 1);
  CHECK(sink.skips().count("implausible value on ODOM_WHEEL") == 2);
  CHECK(sink.skips().count("implausible value on LIDAR_SCAN") == 1);
  CHECK(sink.implausibleCount() == 3);
  // The good scan's no-return code comes from the plausible ranges, not from the 1e308 one.
  const std::string log_path = io::testing::writeTempFile("implausible.lcmlog", std::string());
  sink.writeLog(log_path);
  bus::LogReader reader(log_path);
  int scans = 0;
  while (auto event = reader.next()) {
    if (event->channel != "LIDAR_SCAN") continue;
    cairn::laser_scan_t scan;
    REQUIRE(scan.decode(event->data.data(), 0, static_cast<int>(event->data.size())) > 0);
    CHECK(scan.range_max_m == Approx(3.0 - 0.01));
    ++scans;
  }
  CHECK(scans == 1);
}

TEST_CASE("a bag's 1e308 odometry is dropped and counted") {
  std::vector<io::testing::BagMessageSpec> messages_in;
  for (int k = 0; k < 4; ++k) {
    io::ros::Odometry odom;
    odom.header.stamp_ns = 1'000'000'000LL + k * 100'000'000LL;
    odom.position.x = k == 1 ? 1e308 : 0.1 * k;
    messages_in.push_back({0, odom.header.stamp_ns, io::testing::encode(odom)});
  }
  const auto bag = io::testing::makeBag({{0, "/odom", "nav_msgs/Odometry"}}, messages_in, "none", 10);
  ImportSink sink;
  Progress progress(1);
  importBag(io::testing::writeTempFile("implausible.bag", bag), ImportSettings{}, sink, progress);
  sink.finish();
  CHECK(messages(sink, "ODOM_WHEEL") == 3);
  CHECK(sink.implausibleCount() == 1);
}
