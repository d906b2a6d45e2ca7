// cairn-logger over real LCM: bursts of numbered messages sent back to back, faster than
// any handler runs, are all in the log, once each and in order, and a filtered offline copy
// of a log keeps exactly the channels asked for, byte for byte.
//
// lcm-logger fails the burst case (run this test with CAIRN_TEST_LOGGER=lcm-logger): LCM's
// receive thread queues at most 30 messages for its handler and drops the rest unseen.

#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>

#include "bus/lcm_bus.h"
#include "bus/log_file.h"
#include "support/log_messages.h"
#include "support/process.h"
#include "testing/catch.h"

namespace cairn {
namespace {

using namespace std::chrono_literals;
using testing::ChildProcess;

std::string testPort() { return std::to_string(20000 + getpid() % 20000); }


// As many messages per burst as the kernel's receive buffer surely holds (procman asks for
// 8 MB; the kernel caps it at rmem_max), so that a loss is LCM's queue, not the kernel's.
int burstSize() {
  long rmem_max = 0;
  std::ifstream("/proc/sys/net/core/rmem_max") >> rmem_max;
  return static_cast<int>(std::clamp<long>(std::min<long>(rmem_max, 8 << 20) / 4096, 50, 1000));
}

}  // namespace

TEST_CASE("cairn-logger keeps every message of bursts sent back to back") {
  const std::string url = "udpm://239.255.76.67:" + testPort() + "?ttl=0&recv_buf_size=8388608";
  const auto dir = std::filesystem::path(testing::tempPath("logger", "burst"));
  std::filesystem::create_directories(dir);
  const std::string log_path = (dir / "burst.lcmlog").string();
  const std::string out = (dir / "children.txt").string();
  const char* other = std::getenv("CAIRN_TEST_LOGGER");
  const std::string program = other && *other ? other : testing::binDir() + "/cairn-logger";

  bus::LcmBus bus(url);
  const auto pump = [&] { bus.handle(5); };
  const uint8_t probe = 1;
  ChildProcess logger({program, "-q", "-f", "--flush-interval=10", "--lcm-url=" + url, log_path}, out);
  REQUIRE(testing::waitUntil([&] { return logger.poll() || testing::logHasChannel(log_path, "PROBE_START"); },
                             [&] { bus.publishRaw("PROBE_START", &probe, 1); pump(); }, 20s));
  REQUIRE_FALSE(logger.poll().has_value());

  const int burst = burstSize();
  constexpr int kBursts = 10;
  int64_t n = 0;
  uint8_t payload[64] = {};
  for (int b = 0; b < kBursts; ++b) {
    for (int i = 0; i < burst; ++i, ++n) {
      std::memcpy(payload, &n, sizeof n);
      bus.publishRaw("BURST", payload, sizeof payload);
    }
    // Between bursts the load pauses a little (pacing the sender, not waiting for a state).
    for (int k = 0; k < 10; ++k) pump();
  }
  REQUIRE(testing::waitUntil([&] { return logger.poll() || testing::logHasChannel(log_path, "PROBE_END"); },
                             [&] { bus.publishRaw("PROBE_END", &probe, 1); pump(); }, 60s));
  logger.signal(SIGINT);
  REQUIRE(logger.waitFor(30s).has_value());
  CHECK(*logger.poll() == 0);

  std::vector<int64_t> numbers;
  bus::LogReader reader(log_path);
  int64_t previous_event = -1;
  while (auto event = reader.next()) {
    CHECK(event->event_number == previous_event + 1);
    previous_event = event->event_number;
    if (event->channel != "BURST") continue;
    REQUIRE(event->data.size() == sizeof payload);
    int64_t v = 0;
    std::memcpy(&v, event->data.data(), sizeof v);
    numbers.push_back(v);
  }
  INFO(program << ": " << numbers.size() << " of " << n << " logged, bursts of " << burst);
  CHECK(static_cast<int64_t>(numbers.size()) == n);
  CHECK(std::is_sorted(numbers.begin(), numbers.end()));
  CHECK(std::set<int64_t>(numbers.begin(), numbers.end()).size() == numbers.size());
  std::filesystem::remove_all(dir);
}

TEST_CASE("cairn-logger offline: a copy of a log, only the channels asked for, byte for byte") {
  const auto dir = std::filesystem::path(testing::tempPath("logger", "offline"));
  std::filesystem::create_directories(dir);
  const std::string in = (dir / "in.lcmlog").string(), copy = (dir / "copy.lcmlog").string();
  {
    bus::LogWriter writer(in);
    for (int i = 0; i < 300; ++i) {
      const std::vector<uint8_t> data(static_cast<size_t>(1 + i), static_cast<uint8_t>(i));
      writer.write(1'700'000'000'000'000 + 1000 * i, i % 3 ? "SCAN_" + std::to_string(i % 3) : "ODOM", data.data(),
                   data.size());
    }
  }
  const std::string out = (dir / "children.txt").string();
  REQUIRE(testing::runToEnd({testing::binDir() + "/cairn-logger", "--offline", in, "-o", (dir / "status.lcmlog").string(),
                             "-c", "SCAN_.*", copy},
                            out, 60s) == 0);
  bus::LogReader a(in), b(copy);
  int kept = 0;
  while (auto e = a.next()) {
    if (e->channel.rfind("SCAN_", 0) != 0) continue;
    auto f = b.next();
    REQUIRE(f.has_value());
    CHECK(f->channel == e->channel);
    CHECK(f->utime == e->utime);
    CHECK(f->data == e->data);
    ++kept;
  }
  CHECK_FALSE(b.next().has_value());
  CHECK(kept == 200);
  // Refuses to overwrite without -f; exit 1 with a line saying so.
  CHECK(testing::runToEnd({testing::binDir() + "/cairn-logger", "--offline", in, "-o", (dir / "s2.lcmlog").string(), copy},
                          out, 60s) == 1);
  CHECK(testing::runToEnd({testing::binDir() + "/cairn-logger", "--split-mb", "5", copy}, out, 60s) == 2);
  std::filesystem::remove_all(dir);
}

}  // namespace cairn
