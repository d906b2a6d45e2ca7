#include "bus/log_file.h"

#include <filesystem>
#include <fstream>
#include <iterator>

#include "cairn/laser_scan_t.hpp"
#include "cairn/pose2_stamped_t.hpp"
#include "testing/catch.h"
#include "testing/read_file.h"

namespace cairn::bus {
namespace {

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("cairn_log_test_" + name)).string();
}

void writeAll(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

// Three events of 10, 20 and 30 bytes on channels A, BB, CCC.
std::string writeSample(const std::string& name) {
  const std::string path = tempPath(name);
  LogWriter writer(path);
  for (int i = 1; i <= 3; ++i) {
    const std::vector<uint8_t> data(static_cast<size_t>(10 * i), static_cast<uint8_t>(i));
    writer.write(1000 * i, std::string(static_cast<size_t>(i), static_cast<char>('A' + i - 1)), data.data(), data.size());
  }
  return path;
}

std::vector<LogEvent> readEvents(LogReader& reader) {
  std::vector<LogEvent> events;
  while (auto event = reader.next()) events.push_back(*event);
  return events;
}

}  // namespace

TEST_CASE("log files round-trip events") {
  LogReader reader(writeSample("roundtrip"));
  const auto events = readEvents(reader);
  REQUIRE(events.size() == 3);
  CHECK(events[1].channel == "BB");
  CHECK(events[1].utime == 2000);
  CHECK(events[1].event_number == 1);
  CHECK(events[2].data == std::vector<uint8_t>(30, 3));
  CHECK(reader.problems().empty());
}

TEST_CASE("a truncated log keeps the intact events and names the offset") {
  const std::string path = writeSample("truncated");
  auto bytes = cairn::testing::readFileBytes(path);
  const size_t full = bytes.size();
  bytes.resize(full - 5);
  writeAll(path, bytes);
  LogReader reader(path);
  const auto events = readEvents(reader);
  CHECK(events.size() == 2);
  REQUIRE(reader.problems().size() == 1);
  // Event 3 starts after two events of 28+1+10 and 28+2+20 bytes.
  CHECK(reader.problems()[0] == path + ": byte 89: truncated event: needs 33 bytes, 28 left");
}

TEST_CASE("garbage between events is skipped and counted") {
  const std::string path = writeSample("garbage");
  auto bytes = cairn::testing::readFileBytes(path);
  bytes.insert(bytes.begin() + 39, {0xde, 0xad, 0xbe, 0xef, 0x00});
  writeAll(path, bytes);
  LogReader reader(path);
  const auto events = readEvents(reader);
  CHECK(events.size() == 3);
  CHECK(reader.skippedBytes() == 5);
  REQUIRE(reader.problems().size() == 1);
  CHECK(reader.problems()[0] == path + ": byte 39: skipped 5 bytes that are not an event");
}

TEST_CASE("a damaged header does not hide the events after it") {
  const std::string path = writeSample("badheader");
  auto bytes = cairn::testing::readFileBytes(path);
  // Channel length of event 2 (offset 39 + 20) set to a huge value.
  bytes[39 + 20] = 0x7f;
  writeAll(path, bytes);
  LogReader reader(path);
  const auto events = readEvents(reader);
  REQUIRE(events.size() == 2);
  CHECK(events[1].channel == "CCC");
  CHECK_FALSE(reader.problems().empty());
  CHECK(reader.problems()[0].find("byte 39: bad event header") != std::string::npos);
}

TEST_CASE("random damage never crashes the reader") {
  const std::string path = writeSample("fuzz");
  const auto original = cairn::testing::readFileBytes(path);
  uint32_t state = 12345;
  for (int round = 0; round < 300; ++round) {
    auto bytes = original;
    for (int k = 0; k < 4; ++k) {
      state = state * 1664525u + 1013904223u;
      bytes[state % bytes.size()] = static_cast<uint8_t>(state >> 24);
    }
    state = state * 1664525u + 1013904223u;
    bytes.resize(bytes.size() - state % 20);
    writeAll(path, bytes);
    LogReader reader(path);
    const auto events = readEvents(reader);
    CHECK(events.size() <= 3);
    CHECK(reader.offset() == static_cast<int64_t>(bytes.size()));
  }
}

TEST_CASE("a missing log is a clear error") {
  CHECK_THROWS_WITH(LogReader("/nonexistent/x.lcmlog"), Catch::Contains("/nonexistent/x.lcmlog: cannot open log"));
}

TEST_CASE("an event decodes only when it is exactly one well-formed message, whatever its counts claim") {
  cairn::laser_scan_t scan{};
  scan.utime = 5;
  scan.num_beams = 2;
  scan.ranges_m = {1.0f, 2.0f};
  scan.angles_rad = {0.0f, 0.1f};
  scan.time_offset_s = {0.0f, 0.0f};
  scan.intensities = {0.0f, 0.0f};
  std::vector<uint8_t> bytes(static_cast<size_t>(scan.getEncodedSize()));
  scan.encode(bytes.data(), 0, static_cast<int>(bytes.size()));

  cairn::laser_scan_t decoded{};
  REQUIRE(decodeEvent(bytes, &decoded));
  CHECK(decoded.ranges_m == scan.ranges_m);

  cairn::pose2_stamped_t other{};
  CHECK_FALSE(decodeEvent(bytes, &other));  // another type's fingerprint
  bytes.push_back(0);
  CHECK_FALSE(decodeEvent(bytes, &decoded));  // a trailing byte
  bytes.pop_back();

  // The same scan claiming 10^8 beams: the generated decode would allocate 1.6 GB for the
  // four arrays before finding the bytes missing; the schema walk refuses it first.
  cairn::laser_scan_t empty{};
  std::vector<uint8_t> claim(static_cast<size_t>(empty.getEncodedSize()));
  empty.encode(claim.data(), 0, static_cast<int>(claim.size()));
  const uint32_t beams = 100'000'000;
  for (int i = 0; i < 4; ++i) claim[claim.size() - 4 + static_cast<size_t>(i)] = static_cast<uint8_t>(beams >> (24 - 8 * i));
  CHECK_FALSE(decodeEvent(claim, &decoded));
  CHECK(decoded.ranges_m.capacity() < 1000);
}

TEST_CASE("a reader seeks back to an event by the offset it had before reading it") {
  const std::string path = writeSample("seek");
  LogReader reader(path);
  reader.next();
  const int64_t second = reader.offset();
  REQUIRE(reader.next()->channel == "BB");
  reader.next();
  CHECK_FALSE(reader.next());
  reader.seek(second);
  const auto again = reader.next();
  REQUIRE(again);
  CHECK(again->channel == "BB");
  CHECK(again->utime == 2000);
  reader.seek(0);
  CHECK(reader.next()->channel == "A");
  std::filesystem::remove(path);
}

}  // namespace cairn::bus
