#include "bus/lcm_schema.h"

#include <cmath>
#include <limits>

#include "bus/lcm_walker.h"
#include "bus/lcm_type_list.h"
#include "testing/catch.h"

namespace cairn::bus {
namespace {

template <class Msg> std::vector<uint8_t> encode(const Msg& msg) {
  std::vector<uint8_t> bytes(static_cast<size_t>(msg.getEncodedSize()));
  msg.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

template <class Msg> void checkType(int* checked) {
  const LcmStruct* type = LcmSchemas::cairn().byName(Msg::getTypeName());
  INFO(Msg::getTypeName());
  REQUIRE(type != nullptr);
  CHECK(type->fingerprint == Msg::getHash());
  const Msg zero{};
  const auto bytes = encode(zero);
  const LcmWalk walk = walkLcm(LcmSchemas::cairn(), bytes.data(), bytes.size());
  CHECK(walk.type == type);
  CHECK(walk.ok());
  CHECK(walk.problem.empty());
  // The smallest encoding is the zero message's (empty arrays, empty strings).
  CHECK(type->min_encoded_size == static_cast<int>(bytes.size()) - 8);
  ++*checked;
}

template <class... Msgs> int checkTypes() {
  int checked = 0;
  (checkType<Msgs>(&checked), ...);
  return checked;
}

laser_scan_t scan(int n) {
  laser_scan_t msg{};
  msg.utime = 42;
  msg.frame_id = "laser";
  msg.num_beams = n;
  for (int i = 0; i < n; ++i) {
    msg.ranges_m.push_back(1.0f + static_cast<float>(i));
    msg.angles_rad.push_back(0.01f * static_cast<float>(i));
    msg.time_offset_s.push_back(0.0f);
    msg.intensities.push_back(0.0f);
  }
  return msg;
}

// Overwrites the big-endian int32 at byte `at`.
void putInt32(std::vector<uint8_t>* bytes, size_t at, int32_t value) {
  const auto u = static_cast<uint32_t>(value);
  for (int i = 0; i < 4; ++i) (*bytes)[at + static_cast<size_t>(i)] = static_cast<uint8_t>(u >> (24 - 8 * i));
}

// Byte offset of laser_scan_t.num_beams for a frame_id of `frame_length` characters.
size_t numBeamsOffset(size_t frame_length) { return 8 + 8 + 4 + frame_length + 1 + 3 * 4; }

}  // namespace

TEST_CASE("every cairn type's schema has the generated class's fingerprint and smallest size") {
  const int checked =
      checkTypes<CAIRN_LCM_TYPES>();
  // A new .lcm file must be added to bus/lcm_type_list.h.
  CHECK(checked == static_cast<int>(LcmSchemas::cairn().all().size()));
}

TEST_CASE("the walker follows arrays, nested structs and strings to the message's end") {
  trajectory_t trajectory{};
  trajectory.utime = 7;
  trajectory.frame_id = "map";
  trajectory.num_poses = 3;
  trajectory.pose_utimes = {1, 2, 3};
  trajectory.poses = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}};
  pm_output_t output{};
  output.host = "robot";
  output.num_lines = 2;
  output.command = {"mapper", "fusion"};
  output.line = {"hello", ""};
  camera_markers_t markers{};
  markers.num_markers = 2;
  markers.markers.resize(2);
  markers.markers[1].corners_px[3][1] = 5.0f;
  occupancy_grid_t grid{};
  grid.num_bytes = 5;
  grid.data = {1, 2, 3, 4, 5};
  for (const auto& bytes : {encode(trajectory), encode(output), encode(markers), encode(grid), encode(scan(360))}) {
    const LcmWalk walk = walkLcm(LcmSchemas::cairn(), bytes.data(), bytes.size());
    INFO(walk.problem);
    CHECK(walk.ok());
  }
  int64_t utime = 0;
  const auto bytes = encode(trajectory);
  REQUIRE(readUtime(bytes.data(), bytes.size(), &utime));
  CHECK(utime == 7);
}

TEST_CASE("counts beyond the message's bytes are malformed before anything is read") {
  auto bytes = encode(scan(2));
  const size_t at = numBeamsOffset(5);
  for (const int32_t claimed : {100'000'000, std::numeric_limits<int32_t>::max(), -1, 3}) {
    INFO(claimed);
    putInt32(&bytes, at, claimed);
    const LcmWalk walk = walkLcm(LcmSchemas::cairn(), bytes.data(), bytes.size());
    CHECK(walk.malformed);
    CHECK(walk.problem.find("num_beams") != std::string::npos);
  }
  putInt32(&bytes, at, 1);  // fits, but leaves bytes over
  CHECK(walkLcm(LcmSchemas::cairn(), bytes.data(), bytes.size()).problem == "16 bytes after the message");
}

TEST_CASE("bad string lengths, truncation and unknown fingerprints are malformed") {
  auto bytes = encode(scan(1));
  for (const int32_t length : {0, -5, 1'000'000}) {
    auto bad = bytes;
    putInt32(&bad, 16, length);  // frame_id's length
    const LcmWalk walk = walkLcm(LcmSchemas::cairn(), bad.data(), bad.size());
    CHECK(walk.malformed);
    CHECK(walk.problem.find("frame_id") == 0);
  }
  CHECK(walkLcm(LcmSchemas::cairn(), bytes.data(), bytes.size() - 1).malformed);
  bytes[0] ^= 0xff;
  CHECK(walkLcm(LcmSchemas::cairn(), bytes.data(), bytes.size()).problem == "unknown type fingerprint");
  CHECK(walkLcm(LcmSchemas::cairn(), bytes.data(), 3).malformed);
}

TEST_CASE("non-finite values are found by field, except where the type allows them") {
  auto msg = scan(4);
  msg.ranges_m[1] = std::numeric_limits<float>::quiet_NaN();  // "no return": allowed
  msg.ranges_m[2] = std::numeric_limits<float>::infinity();
  auto bytes = encode(msg);
  CHECK(walkLcm(LcmSchemas::cairn(), bytes.data(), bytes.size()).ok());
  msg.angles_rad[3] = std::numeric_limits<float>::quiet_NaN();
  bytes = encode(msg);
  LcmWalk walk = walkLcm(LcmSchemas::cairn(), bytes.data(), bytes.size());
  CHECK_FALSE(walk.malformed);
  CHECK(walk.non_finite);
  CHECK(walk.problem == "angles_rad[3]: nan");
  trajectory_t trajectory{};
  trajectory.num_poses = 1;
  trajectory.pose_utimes = {0};
  trajectory.poses = {{0, std::numeric_limits<double>::infinity(), 0}};
  bytes = encode(trajectory);
  walk = walkLcm(LcmSchemas::cairn(), bytes.data(), bytes.size());
  CHECK(walk.problem == "poses[0].y_m: inf");
}

TEST_CASE("schema syntax errors name the file and line") {
  const auto parse = [](const std::string& text) { LcmSchemas::parse({{"bad.lcm", text}}); };
  CHECK_THROWS_WITH(parse("package p;\nstruct a_t {\n  int32_t n;\n  float x[m];\n}"),
                    "bad.lcm:4: array size 'm' is not an earlier field");
  CHECK_THROWS_WITH(parse("struct a_t { b_t inner; }"), "bad.lcm: a_t.inner: unknown type b_t");
  CHECK_THROWS_WITH(parse("struct a_t { int32_t n }"), "bad.lcm:1: expected ';', got '}'");
  CHECK_NOTHROW(parse("package p;\nstruct a_t {\n  const int32_t K = 3;\n  int8_t n; double v[n][2];  // @nonfinite\n}"));
}

}  // namespace cairn::bus
