#include "io/bag_reader.h"

#include <algorithm>

#include "io/test_support.h"
#include "testing/catch.h"

using namespace cairn::io;
using namespace cairn::io::testing;

namespace {

std::vector<BagMessageSpec> numberedMessages(int n) {
  std::vector<BagMessageSpec> messages;
  for (int i = 0; i < n; ++i) {
    messages.push_back({static_cast<uint32_t>(i % 2), 1000000000LL * (100 + i) + 5, Bytes(8, static_cast<uint8_t>(i))});
  }
  return messages;
}

const std::vector<BagConnectionSpec> kConnections = {{0, "/scan", "sensor_msgs/LaserScan"},
                                                     {1, "/odom", "nav_msgs/Odometry"}};

std::vector<BagMessage> readAll(BagReader& reader) {
  std::vector<BagMessage> out;
  while (auto m = reader.next()) out.push_back(*m);
  return out;
}

}  // namespace

TEST_CASE("bag reader reads uncompressed and bz2 chunks alike") {
  for (const std::string compression : {"none", "bz2"}) {
    const auto path = writeTempFile("good_" + compression + ".bag", makeBag(kConnections, numberedMessages(10), compression, 4));
    BagReader reader(path);
    const auto messages = readAll(reader);
    REQUIRE(messages.size() == 10);
    CHECK(reader.skips().total() == 0);
    CHECK(messages[3].topic == "/odom");
    CHECK(messages[3].datatype == "nav_msgs/Odometry");
    CHECK(messages[3].record_time_ns == 103000000005LL);
    CHECK(messages[3].data == Bytes(8, 3));
    CHECK(reader.connections().size() == 2);
  }
}

TEST_CASE("bag reader refuses a file that is not a v2.0 bag, naming it") {
  const auto path = writeTempFile("not_a.bag", std::string("#ROSBAG V1.2\nxxxxxxxx"));
  CHECK_THROWS_WITH(BagReader(path), Catch::Contains("not_a.bag") && Catch::Contains("byte 0"));
}

TEST_CASE("a bad bz2 chunk loses only its own messages") {
  Bytes bag = makeBag(kConnections, numberedMessages(12), "bz2", 4);
  const auto chunks = chunkSpans(bag);
  REQUIRE(chunks.size() == 3);
  for (size_t i = 20; i < 40; ++i) bag[chunks[1].data_offset + i] ^= 0x5a;
  BagReader reader(writeTempFile("bad_bz2.bag", bag));
  const auto messages = readAll(reader);
  CHECK(messages.size() == 8);
  CHECK(reader.skips().count("bad bz2 chunk") == 1);
  CHECK_THAT(reader.skips().examples().at(0), Catch::Contains("bad_bz2.bag: byte " + std::to_string(chunks[1].data_offset)));
}

TEST_CASE("a cut-off bag keeps the complete messages before the cut") {
  const Bytes bag = makeBag(kConnections, numberedMessages(12), "none", 6);
  const auto chunks = chunkSpans(bag);
  const Bytes cut(bag.begin(), bag.begin() + static_cast<long>(chunks[1].data_offset + 500));
  BagReader reader(writeTempFile("cut.bag", cut));
  const auto messages = readAll(reader);
  CHECK(messages.size() > 6);
  CHECK(messages.size() < 12);
  CHECK(reader.skips().count("cut-off chunk") == 1);
}

TEST_CASE("a cut-off bz2 chunk keeps what decompresses") {
  const Bytes bag = makeBag(kConnections, numberedMessages(12), "bz2", 6);
  const auto chunks = chunkSpans(bag);
  const Bytes cut(bag.begin(), bag.begin() + static_cast<long>(chunks[1].data_offset + 10));
  BagReader reader(writeTempFile("cut_bz2.bag", cut));
  CHECK(readAll(reader).size() >= 6);
  CHECK(reader.skips().count("cut-off chunk") == 1);
}

TEST_CASE("records with an unknown op code are skipped and counted") {
  Bytes bag = makeBag(kConnections, numberedMessages(8), "none", 4);
  const auto chunks = chunkSpans(bag);
  // The op field of the second chunk's header: find "op=\x05" before its data.
  const std::string needle = std::string("op=") + char(0x05);
  const auto start = bag.begin() + static_cast<long>(chunks[1].start);
  const auto it = std::search(start, bag.end(), needle.begin(), needle.end());
  REQUIRE(it != bag.end());
  *(it + 3) = 0x42;
  BagReader reader(writeTempFile("bad_op.bag", bag));
  CHECK(readAll(reader).size() == 4);
  CHECK(reader.skips().count("unknown op code") == 1);
}

TEST_CASE("garbage between records is stepped over") {
  Bytes bag = makeBag(kConnections, numberedMessages(8), "none", 4);
  const auto chunks = chunkSpans(bag);
  bag.insert(bag.begin() + static_cast<long>(chunks[1].start), {0xff, 0xff, 0xff, 0x7f, 0x01, 0x02});
  BagReader reader(writeTempFile("garbage.bag", bag));
  CHECK(readAll(reader).size() == 8);
  CHECK(reader.skips().count("unreadable record") == 1);
  CHECK_THAT(reader.skips().examples().at(0), Catch::Contains("byte " + std::to_string(chunks[1].start)));
}
