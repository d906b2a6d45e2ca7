// Record and replay with the real LCM tools: cairn-demo publishes over UDP multicast,
// lcm-logger records, lcm-logplayer replays, and a subscriber sees the same messages
// in the same order with equal bytes.

#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "bus/lcm_bus.h"
#include "bus/log_file.h"
#include "support/log_messages.h"
#include "support/process.h"
#include "testing/catch.h"

namespace cairn {
namespace {

using namespace std::chrono_literals;
using testing::ChildProcess;

struct Message {
  std::string channel;
  std::vector<uint8_t> bytes;
  bool operator==(const Message& o) const { return channel == o.channel && bytes == o.bytes; }
};

bool isDemoChannel(const std::string& channel) { return channel == "LIDAR_SCAN" || channel == "ODOM_WHEEL"; }

std::vector<Message> demoEventsIn(const std::string& path) {
  std::vector<Message> events;
  bus::LogReader reader(path);
  while (auto event = reader.next()) {
    if (isDemoChannel(event->channel)) events.push_back({event->channel, event->data});
  }
  return events;
}


// A private multicast port per test run, so parallel runs do not hear each other.
std::string testUrl() { return "udpm://239.255.76.67:" + std::to_string(20000 + getpid() % 20000) + "?ttl=0"; }

}  // namespace

TEST_CASE("lcm-logger records cairn-demo and lcm-logplayer replays it unchanged") {
  const std::string url = testUrl();
  const auto dir = std::filesystem::temp_directory_path() / ("cairn_record_replay_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string log_path = (dir / "recorded.lcmlog").string();
  const std::string out = (dir / "children.txt").string();
  const std::string config = (dir / "demo.yaml").string();
  std::ofstream(config) << "rate_hz: 50.0\nroom_radius_m: 5.0\ndrive_radius_m: 2.0\nspeed_mps: 0.5\nnum_beams: 360\n";

  bus::LcmBus bus(url);
  std::vector<Message> received;
  bus.subscribeRaw(".*", [&](const bus::RawMessage& raw) {
    if (!isDemoChannel(raw.channel)) return;
    const auto* p = static_cast<const uint8_t*>(raw.data);
    received.push_back({raw.channel, std::vector<uint8_t>(p, p + raw.size)});
  });
  const auto pump = [&] { bus.handle(20); };
  const uint8_t probe = 1;

  // Record: the logger is ready once a probe we publish shows up in its file.
  ChildProcess logger({"lcm-logger", "-q", "-f", "--flush-interval=10", "--lcm-url=" + url, log_path}, out);
  REQUIRE(testing::waitUntil([&] { return logger.poll() || testing::logHasChannel(log_path, "PROBE_START"); },
                             [&] { bus.publishRaw("PROBE_START", &probe, 1); pump(); }, 10s));
  REQUIRE_FALSE(logger.poll().has_value());

  constexpr int kScans = 40;
  ChildProcess demo({testing::binDir() + "/cairn-demo", "--config", config, "--lcm-url", url, "--count",
                     std::to_string(kScans)}, out);
  REQUIRE(testing::waitUntil([&] { return demo.poll().has_value(); }, pump, 20s));
  CHECK(*demo.poll() == 0);
  REQUIRE(testing::waitUntil([&] { return testing::logHasChannel(log_path, "PROBE_END"); },
                             [&] { bus.publishRaw("PROBE_END", &probe, 1); pump(); }, 10s));
  logger.signal(SIGINT);
  REQUIRE(logger.waitFor(5s).has_value());

  const auto logged = demoEventsIn(log_path);
  CHECK(logged.size() == 2 * kScans);
  CHECK(received == logged);

  // Replay what lcm-logger wrote, then a copy written by cairn's own LogWriter.
  const std::string copy_path = (dir / "copy.lcmlog").string();
  {
    bus::LogWriter writer(copy_path);
    bus::LogReader reader(log_path);
    while (auto event = reader.next()) writer.write(event->utime, event->channel, event->data.data(), event->data.size());
  }
  for (const std::string& path : {log_path, copy_path}) {
    received.clear();
    ChildProcess player({"lcm-logplayer", "--speed=4", "--lcm-url=" + url, path}, out);
    REQUIRE(testing::waitUntil([&] { return player.poll().has_value() && received.size() >= logged.size(); }, pump, 30s));
    CHECK(*player.poll() == 0);
    CHECK(received == logged);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace cairn
