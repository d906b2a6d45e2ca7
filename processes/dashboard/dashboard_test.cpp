#include "channel_meter.h"
#include "map_tiles.h"
#include "testing/catch.h"

namespace cairn::dashboard {

TEST_CASE("only changed tiles are sent after the first map") {
  MapTiles tiles(64);
  GridGeometry g{200, 130, 0.05, -5.0, -3.0};
  std::vector<int8_t> cells(200 * 130, -1);
  bool geometry_changed = false;
  const auto first = tiles.update(g, cells, &geometry_changed);
  CHECK(geometry_changed);
  CHECK(first.size() == 4 * 3);
  CHECK(first.back().width == 200 - 3 * 64);
  CHECK(first.back().height == 130 - 2 * 64);
  cells[70 * 200 + 150] = 100;  // tile (2, 1)
  const auto second = tiles.update(g, cells, &geometry_changed);
  CHECK_FALSE(geometry_changed);
  REQUIRE(second.size() == 1);
  CHECK(second[0].tx == 2);
  CHECK(second[0].ty == 1);
  CHECK(second[0].cells[(70 - 64) * 64 + (150 - 128)] == 100);
  CHECK(tiles.update(g, cells, &geometry_changed).empty());
  g.width = 201;
  CHECK(tiles.update(g, std::vector<int8_t>(201 * 130, 0), &geometry_changed).size() == 12);
  CHECK(geometry_changed);
}

TEST_CASE("channel rates and bandwidth come from the last window") {
  ChannelMeter meter(1.0);
  for (int i = 0; i < 30; ++i) meter.add("LIDAR_SCAN", i * 100'000, 1000);
  const auto rows = meter.rows(3'000'000);
  REQUIRE(rows.size() == 1);
  CHECK(rows[0].count == 30);
  CHECK(rows[0].rate_hz == Approx(10.0).margin(1.0));
  CHECK(rows[0].bandwidth_kbps == Approx(10.0).margin(1.0));
  CHECK(rows[0].age_s == Approx(0.1));
}

TEST_CASE("a publisher inventing channel names gets one row for all of them beyond the meter's limit") {
  ChannelMeter meter(1.0, 4);
  for (int i = 0; i < 1000; ++i) meter.add("NAME_" + std::to_string(i), i * 1000, 10, "cairn.twist_command_t");
  const auto rows = meter.rows(1'000'000);
  REQUIRE(rows.size() == 4);  // three of their own and "(other channels)"
  long total = 0;
  for (const ChannelRow& row : rows) total += row.count;
  CHECK(total == 1000);
  CHECK(meter.typeOf("NAME_999").empty());
  CHECK(meter.typeOf("NAME_0") == "cairn.twist_command_t");
}

}  // namespace cairn::dashboard

#include "browser_commands.h"

namespace cairn::dashboard {

TEST_CASE("browser requests are parsed strictly") {
  std::string error;
  auto goal = parseBrowserRequest(R"({"type":"goal","x_m":1.5,"y_m":-2})", &error);
  REQUIRE(goal);
  CHECK(std::get<GoalRequest>(*goal).x_m == 1.5);
  auto sheriff = parseBrowserRequest(R"({"type":"sheriff","command":"restart sim"})", &error);
  REQUIRE(sheriff);
  CHECK(std::get<SheriffRequest>(*sheriff).command == "restart sim");
  CHECK_FALSE(parseBrowserRequest(R"({"type":"sheriff","command":"quit"})", &error));
  CHECK_FALSE(parseBrowserRequest(R"({"type":"goal","x_m":"a","y_m":0})", &error));
  CHECK(error == "bad fields for 'goal'");
  CHECK_FALSE(parseBrowserRequest("{not json", &error));
  CHECK_FALSE(parseBrowserRequest(R"({"type":"selfdestruct"})", &error));
  CHECK(error == "unknown request type 'selfdestruct'");
}

TEST_CASE("a goal dragged from its position carries the heading, and teleop stays within [-1, 1]") {
  std::string error;
  const auto plain = parseBrowserRequest(R"({"type":"goal","x_m":1,"y_m":2})", &error);
  REQUIRE(plain);
  CHECK_FALSE(std::get<GoalRequest>(*plain).yaw_rad.has_value());
  const auto heading = parseBrowserRequest(R"({"type":"goal","x_m":1,"y_m":2,"yaw_rad":1.25})", &error);
  REQUIRE(heading);
  CHECK(std::get<GoalRequest>(*heading).yaw_rad.value() == 1.25);
  CHECK_FALSE(parseBrowserRequest(R"({"type":"goal","x_m":1,"y_m":2,"yaw_rad":"north"})", &error));
  const auto drive = parseBrowserRequest(R"({"type":"teleop","forward":1,"turn":-0.5})", &error);
  REQUIRE(drive);
  CHECK(std::get<TeleopRequest>(*drive).turn == -0.5);
  CHECK(isAction(*drive));
  CHECK_FALSE(parseBrowserRequest(R"({"type":"teleop","forward":3,"turn":0})", &error));
  CHECK_FALSE(parseBrowserRequest(R"({"type":"teleop","forward":1e400,"turn":0})", &error));
}

TEST_CASE("plots, fields and playback controls are views, opening a log is an action") {
  std::string error;
  const auto plot = parseBrowserRequest(R"({"type":"plot_add","channel":"ODOM_ESTIMATE","path":"vx_mps"})", &error);
  REQUIRE(plot);
  CHECK(std::get<PlotRequest>(*plot).add);
  CHECK_FALSE(isAction(*plot));
  CHECK_FALSE(parseBrowserRequest(R"({"type":"plot_add","channel":"","path":"vx_mps"})", &error));
  const auto seek = parseBrowserRequest(R"({"type":"playback","action":"seek","value":12.5})", &error);
  REQUIRE(seek);
  CHECK(std::get<PlaybackControlRequest>(*seek).value == 12.5);
  CHECK_FALSE(isAction(*seek));
  CHECK_FALSE(parseBrowserRequest(R"({"type":"playback","action":"rewind"})", &error));
  CHECK_FALSE(parseBrowserRequest(R"({"type":"playback","action":"seek"})", &error));
  const auto open = parseBrowserRequest(R"({"type":"playback_open","path":"logs/a.lcmlog"})", &error);
  REQUIRE(open);
  CHECK(isAction(*open));
}

}  // namespace cairn::dashboard

#include <set>

#include "bus/grid_conversion.h"
#include "bus/memory_bus.h"
#include "cairn/process_status_t.hpp"
#include "dashboard_view.h"

namespace cairn::dashboard {
namespace {

struct KeySink : FrameSink {
  std::set<std::string> keys;
  void sticky(const std::string& key, const std::string&) override { keys.insert(key); }
  void sendTo(uint64_t, const std::string&) override {}
  void reset() override { keys.clear(); }
};

// Each message a millisecond after the previous one, as a publisher's stamps would be.
template <class Msg> void inject(bus::MemoryBus& bus, const std::string& channel, Msg msg) {
  bus.setNow(bus.now() + 1000);
  msg.utime = bus.now();
  std::vector<uint8_t> bytes(static_cast<size_t>(msg.getEncodedSize()));
  msg.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  bus.inject(channel, bus.now(), bytes.data(), static_cast<int>(bytes.size()));
  bus.handleAll();
}

}  // namespace

TEST_CASE("a grid beyond max_map_cells is dropped and counted before it is decoded, and one within it is shown") {
  bus::MemoryBus bus;
  bus.setNow(1'700'000'000'000'000);
  KeySink sink;
  PlotSampler plots(8);
  FrameAlignment alignment;
  DashboardOptions options;
  options.max_map_cells = 100;
  DashboardView view(bus, sink, plots, alignment, options);
  bus::GridHeader header;
  header.utime = bus.now();
  header.width = 20;
  header.height = 20;
  inject(bus, "MAP", bus::toGridMsg(header, std::vector<int8_t>(400, 0)));
  CHECK(sink.keys.count("grid:MAP") == 0);
  REQUIRE(bus.stats("MAP") != nullptr);
  CHECK(bus.stats("MAP")->dropped == 1);
  CHECK(bus.stats("MAP")->last_problem.find("max_map_cells") != std::string::npos);
  header.width = 10;
  header.height = 10;
  inject(bus, "MAP", bus::toGridMsg(header, std::vector<int8_t>(100, 0)));
  CHECK(sink.keys.count("grid:MAP") == 1);
  CHECK(bus.stats("MAP")->dropped == 1);
}

TEST_CASE("statuses under invented process names stop at the table's limit and are counted") {
  bus::MemoryBus bus;
  bus.setNow(1'700'000'000'000'000);
  KeySink sink;
  PlotSampler plots(8);
  FrameAlignment alignment;
  DashboardView view(bus, sink, plots, alignment, DashboardOptions{});
  const int names = static_cast<int>(ChannelMeter::kMaxChannels) + 100;
  for (int i = 0; i < names; ++i) {
    cairn::process_status_t status{};
    status.utime = bus.now();
    status.name = "p" + std::to_string(i);
    inject(bus, "STATUS_P", status);
  }
  REQUIRE(bus.stats("STATUS_.*") != nullptr);
  CHECK(bus.stats("STATUS_.*")->dropped == 100);
  // A process already in the table is still updated.
  cairn::process_status_t known{};
  known.utime = bus.now();
  known.name = "p0";
  inject(bus, "STATUS_P", known);
  CHECK(bus.stats("STATUS_.*")->dropped == 100);
}

}  // namespace cairn::dashboard
