#include "message_json.h"

#include <cmath>
#include <limits>
#include <vector>

#include "bus/lcm_type_list.h"
#include "testing/catch.h"

namespace cairn::spy {
namespace {

template <class Msg> std::vector<uint8_t> encode(const Msg& msg) {
  std::vector<uint8_t> bytes(static_cast<size_t>(msg.getEncodedSize()));
  msg.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

// The zero message of each type prints as an object with every field of its schema, in order.
template <class... Msgs> int checkTypes() {
  int checked = 0;
  const auto one = [&checked](const auto& msg) {
    const auto bytes = encode(msg);
    const DecodedMessage d = messageJson(bus::LcmSchemas::cairn(), bytes.data(), bytes.size());
    const bus::LcmStruct* type = bus::LcmSchemas::cairn().byName(d.type);
    INFO(d.type << ": " << d.problem);
    REQUIRE(type);
    REQUIRE(d.fields.is_object());
    std::vector<std::string> keys, names;
    for (const auto& [key, value] : d.fields.items()) keys.push_back(key);
    for (const auto& field : type->fields) names.push_back(field.name);
    CHECK(keys == names);
    // Text that parses back to the same JSON.
    CHECK(Json::parse(d.fields.dump()) == d.fields);
    ++checked;
  };
  (one(Msgs{}), ...);
  return checked;
}

}  // namespace

TEST_CASE("cairn-spy echo prints every cairn type with all its fields") {
  const int checked =
      checkTypes<CAIRN_LCM_TYPES>();
  // A new .lcm file must be added to bus/lcm_type_list.h.
  CHECK(checked == static_cast<int>(bus::LcmSchemas::cairn().all().size()));
}

TEST_CASE("cairn-spy echo prints nested structs, arrays, strings, no-returns as null and long byte arrays by size") {
  trajectory_t trajectory{};
  trajectory.utime = 7;
  trajectory.frame_id = "map";
  trajectory.num_poses = 2;
  trajectory.pose_utimes = {1, 2};
  trajectory.poses = {{1.5, 2, 3}, {4, 5, 6}};
  auto bytes = encode(trajectory);
  DecodedMessage d = messageJson(bus::LcmSchemas::cairn(), bytes.data(), bytes.size());
  CHECK(d.type == "trajectory_t");
  CHECK(d.fields["frame_id"] == "map");
  CHECK(d.fields["pose_utimes"] == Json::array({1, 2}));
  CHECK(d.fields["poses"][0]["x_m"] == 1.5);
  CHECK(d.fields["poses"][1]["yaw_rad"] == 6.0);

  laser_scan_t scan{};
  scan.num_beams = 2;
  scan.ranges_m = {1.0f, std::numeric_limits<float>::infinity()};
  scan.angles_rad = {0.0f, 0.5f};
  scan.time_offset_s = {0.0f, 0.01f};
  scan.intensities = {0.0f, 0.0f};
  bytes = encode(scan);
  d = messageJson(bus::LcmSchemas::cairn(), bytes.data(), bytes.size());
  CHECK(d.fields["ranges_m"][0] == 1.0);
  CHECK(d.fields["ranges_m"][1].is_null());

  occupancy_grid_t grid{};
  grid.num_bytes = 100;
  grid.data.assign(100, 3);
  bytes = encode(grid);
  d = messageJson(bus::LcmSchemas::cairn(), bytes.data(), bytes.size(), 64);
  CHECK(d.fields["data"] == "<100 bytes>");
  grid.num_bytes = 3;
  grid.data = {1, 2, 3};
  bytes = encode(grid);
  d = messageJson(bus::LcmSchemas::cairn(), bytes.data(), bytes.size(), 64);
  CHECK(d.fields["data"] == Json::array({1, 2, 3}));
}

TEST_CASE("cairn-spy echo says what is wrong with a message it cannot read") {
  const auto bytes = encode(goal_t{});
  const std::vector<uint8_t> cut(bytes.begin(), bytes.end() - 3);
  const DecodedMessage d = messageJson(bus::LcmSchemas::cairn(), cut.data(), cut.size());
  CHECK(d.type == "goal_t");
  CHECK(d.fields.is_null());
  CHECK_FALSE(d.problem.empty());
  const std::vector<uint8_t> unknown(16, 0xab);
  CHECK(messageJson(bus::LcmSchemas::cairn(), unknown.data(), unknown.size()).type.empty());
}

}  // namespace cairn::spy
