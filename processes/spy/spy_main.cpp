// cairn-spy-text: headless introspection of the bus, without X11 or Java; `cairn-spy list |
// echo | hz` runs it. Every cairn type is decoded from the .lcm schemas built in.
//   cairn-spy list [--duration S] [--json]        channels seen, their type, rate and bandwidth
//   cairn-spy echo CHANNEL [-n N] [--pretty]      each message as one JSON line (CHANNEL: an LCM regex)
//   cairn-spy hz CHANNEL [--count N] [--json]     the rate once a second, with the gaps between messages

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bus/lcm_bus.h"
#include "message_json.h"

namespace {

using Clock = std::chrono::steady_clock;
using cairn::spy::Json;

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string typeOf(const void* data, int size) {
  if (size < 8) return "";
  const auto* b = static_cast<const uint8_t*>(data);
  uint64_t fingerprint = 0;
  for (int i = 0; i < 8; ++i) fingerprint = (fingerprint << 8) | b[i];
  const auto* type = cairn::bus::LcmSchemas::cairn().byFingerprint(static_cast<int64_t>(fingerprint));
  return type ? type->name : "";
}

int list(cairn::bus::LcmBus& bus, double duration_s, bool json) {
  struct Row {
    std::string type;
    long count = 0;
    long bytes = 0;
  };
  std::map<std::string, Row> rows;
  bus.subscribeRaw(".*", [&rows](const cairn::bus::RawMessage& raw) {
    Row& row = rows[raw.channel];
    if (row.type.empty()) row.type = typeOf(raw.data, raw.size);
    ++row.count;
    row.bytes += raw.size;
  });
  const auto start = Clock::now();
  while (secondsSince(start) < duration_s) bus.handle(50);
  const double d = secondsSince(start);
  if (json) {
    Json out = Json::array();
    for (const auto& [channel, r] : rows) {
      out.push_back({{"channel", channel}, {"type", r.type}, {"count", r.count}, {"hz", r.count / d}, {"kBps", r.bytes / d / 1e3}});
    }
    std::printf("%s\n", out.dump().c_str());
    return 0;
  }
  std::printf("%-24s %-28s %8s %8s %9s\n", "channel", "type", "msgs", "Hz", "kB/s");
  for (const auto& [channel, r] : rows) {
    std::printf("%-24s %-28s %8ld %8.2f %9.2f\n", channel.c_str(), r.type.empty() ? "(not a cairn type)" : r.type.c_str(),
                r.count, r.count / d, r.bytes / d / 1e3);
  }
  if (rows.empty()) std::fprintf(stderr, "cairn-spy: no messages in %.1f s\n", d);
  return 0;
}

int echo(cairn::bus::LcmBus& bus, const std::string& channel, long max_messages, bool pretty) {
  long printed = 0;
  bus.subscribeRaw(channel, [&](const cairn::bus::RawMessage& raw) {
    if (max_messages > 0 && printed >= max_messages) return;
    const auto decoded = cairn::spy::messageJson(cairn::bus::LcmSchemas::cairn(), raw.data, static_cast<size_t>(raw.size));
    Json line = {{"channel", raw.channel}, {"type", decoded.type}, {"recv_utime", raw.recv_utime}};
    if (!decoded.problem.empty()) line["problem"] = decoded.problem;
    line["message"] = decoded.fields;
    std::printf("%s\n", line.dump(pretty ? 2 : -1).c_str());
    std::fflush(stdout);
    ++printed;
  });
  while (max_messages <= 0 || printed < max_messages) bus.handle(100);
  return 0;
}

int hz(cairn::bus::LcmBus& bus, const std::string& channel, long lines, bool json) {
  std::vector<double> arrivals;  // seconds, this window
  long total = 0;
  const auto start = Clock::now();
  bus.subscribeRaw(channel, [&](const cairn::bus::RawMessage&) {
    arrivals.push_back(secondsSince(start));
    ++total;
  });
  auto window = Clock::now();
  for (long printed = 0; lines <= 0 || printed < lines;) {
    bus.handle(20);
    const double d = secondsSince(window);
    if (d < 1.0) continue;
    std::vector<double> gaps;
    for (size_t i = 1; i < arrivals.size(); ++i) gaps.push_back(1e3 * (arrivals[i] - arrivals[i - 1]));
    const double rate = arrivals.size() / d;
    const double mean = gaps.empty() ? 0.0 : (arrivals.back() - arrivals.front()) * 1e3 / static_cast<double>(gaps.size());
    const double lo = gaps.empty() ? 0.0 : *std::min_element(gaps.begin(), gaps.end());
    const double hi = gaps.empty() ? 0.0 : *std::max_element(gaps.begin(), gaps.end());
    if (json) {
      std::printf("%s\n", Json({{"channel", channel}, {"hz", rate}, {"gap_min_ms", lo}, {"gap_mean_ms", mean}, {"gap_max_ms", hi},
                                {"total", total}}).dump().c_str());
    } else {
      std::printf("%s: %.2f Hz  gaps min %.1f / mean %.1f / max %.1f ms  (%ld messages)\n", channel.c_str(), rate, lo, mean, hi, total);
    }
    std::fflush(stdout);
    arrivals.clear();
    window = Clock::now();
    ++printed;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cairn-spy: headless introspection of the LCM bus; every cairn type decoded as text/JSON", "cairn-spy"};
  std::string url;
  app.add_option("--lcm-url", url, "LCM URL (default: $LCM_DEFAULT_URL, else LCM's own)");
  app.require_subcommand(1);
  double duration_s = 2.0;
  bool json = false, pretty = false;
  std::string channel;
  long count = 0;
  auto* list_cmd = app.add_subcommand("list", "channels seen, their cairn type, rate and bandwidth");
  list_cmd->add_option("--duration", duration_s, "seconds to listen")->capture_default_str();
  list_cmd->add_flag("--json", json, "one JSON array");
  auto* echo_cmd = app.add_subcommand("echo", "each message on CHANNEL (an LCM regex) as one JSON line");
  echo_cmd->add_option("channel", channel, "channel")->required();
  echo_cmd->add_option("-n,--count", count, "stop after N messages (0: never)");
  echo_cmd->add_flag("--pretty", pretty, "indented JSON");
  auto* hz_cmd = app.add_subcommand("hz", "the rate of CHANNEL once a second, with the gaps between messages");
  hz_cmd->add_option("channel", channel, "channel")->required();
  hz_cmd->add_option("--count", count, "stop after N lines (0: never)");
  hz_cmd->add_flag("--json", json, "JSON lines");
  CLI11_PARSE(app, argc, argv);
  try {
    cairn::bus::LcmBus bus(url);
    if (*list_cmd) return list(bus, duration_s, json);
    if (*echo_cmd) return echo(bus, channel, count, pretty);
    return hz(bus, channel, count, json);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cairn-spy: %s\n", e.what());
    return 1;
  }
}
