// Seeded mutation fuzzing of every reader: damaged copies of a valid file must be read
// without crashing (run under ASan/UBSan in CI). Bounded in iterations and time.

#include <chrono>
#include <functional>
#include <random>

#include "io/bag_reader.h"
#include "io/carmen_reader.h"
#include "io/mines_reader.h"
#include "io/pose_graph_reader.h"
#include "io/relations_reader.h"
#include "io/test_support.h"
#include "io/tum.h"
#include "testing/catch.h"

using namespace cairn::io;
using namespace cairn::io::testing;

namespace {

constexpr int kIterations = 400;
constexpr auto kTimeBudget = std::chrono::milliseconds(1500);  // per file kind; a reader test stays < 5 s

Bytes mutate(const Bytes& seed, std::mt19937& rng) {
  Bytes b = seed;
  const int edits = 1 + static_cast<int>(rng() % 6);
  for (int e = 0; e < edits && !b.empty(); ++e) {
    const size_t at = rng() % b.size();
    const size_t span = std::min<size_t>(1 + rng() % 16, b.size() - at);
    switch (rng() % 6) {
      case 0: b[at] ^= static_cast<uint8_t>(1u << (rng() % 8)); break;
      case 1: b[at] = static_cast<uint8_t>(rng()); break;
      case 2: b.resize(at); break;
      case 3: b.erase(b.begin() + static_cast<long>(at), b.begin() + static_cast<long>(at + span)); break;
      case 4: b.insert(b.begin() + static_cast<long>(at), b.begin() + static_cast<long>(at),
                       b.begin() + static_cast<long>(at + span)); break;
      default: b.insert(b.begin() + static_cast<long>(at), {0xff, 0xff, 0xff, 0x7f}); break;
    }
  }
  return b;
}

// Returns how many mutants were read; a crash fails the whole test binary.
int fuzz(const std::string& name, const Bytes& seed, const std::function<void(const std::string&)>& read_all) {
  std::mt19937 rng(20260313);
  const auto deadline = std::chrono::steady_clock::now() + kTimeBudget;
  int done = 0;
  for (; done < kIterations && std::chrono::steady_clock::now() < deadline; ++done) {
    const std::string path = writeTempFile(name, mutate(seed, rng));
    try {
      read_all(path);
    } catch (const std::runtime_error&) {
      // Files that cannot be opened at all (not a bag any more) are refused with a message.
    }
  }
  return done;
}

Bytes text(const std::string& s) { return Bytes(s.begin(), s.end()); }

Bytes seedBag(const std::string& compression) {
  ros::LaserScan scan;
  scan.header.frame_id = "laser";
  scan.ranges.assign(30, 1.5f);
  ros::Odometry odom;
  odom.child_frame_id = "base_link";
  std::vector<BagMessageSpec> messages;
  for (int i = 0; i < 6; ++i) {
    messages.push_back({0, i * 100000000LL, encode(scan)});
    messages.push_back({1, i * 100000000LL, encode(odom)});
  }
  return makeBag({{0, "/scan", "sensor_msgs/LaserScan"}, {1, "/odom", "nav_msgs/Odometry"}}, messages, compression, 4);
}

void readBag(const std::string& path) {
  BagReader reader(path);
  while (auto m = reader.next()) {
    ros::LaserScan scan;
    ros::Odometry odom;
    (void)(m->datatype == "sensor_msgs/LaserScan" ? ros::decode(m->data, &scan) : ros::decode(m->data, &odom));
  }
}

}  // namespace

TEST_CASE("fuzz: bag reader survives damaged bz2 and uncompressed bags") {
  CHECK(fuzz("fuzz_bz2.bag", seedBag("bz2"), readBag) > 20);
  CHECK(fuzz("fuzz_none.bag", seedBag("none"), readBag) > 20);
}

TEST_CASE("fuzz: CARMEN reader survives damaged logs") {
  const std::string log =
      "# comment\nPARAM robot_frontlaser_offset 0.1 nohost 0\n"
      "FLASER 3 1.0 2.0 81.91 0.1 0 0.5 0 0 0.5 100.5 host 100.6\nODOM 0.2 0.1 0.6 0.3 0.1 0 100.7 host 100.8\n"
      "ROBOTLASER1 0 -1.57 3.14 0.0175 50.0 0.01 0 2 5.0 6.0 0 0.1 0 0 0 0 0 0 0 0.5 0.5 0 102.0 host 102.1\n"
      "RAWLASER1 0 -2.0 4.0 0.5 30.0 0.01 0 3 1 2 3 1 7 103.0 host 103.1\n";
  CHECK(fuzz("fuzz.clf", text(log), [](const std::string& path) {
          CarmenReader reader(path);
          while (reader.next()) {
          }
        }) > 20);
  const Bytes gz = readFile(writeTempGzip("fuzz_seed.log.gz", log + log));
  CHECK(fuzz("fuzz.log.gz", gz, [](const std::string& path) {
          CarmenReader reader(path);
          while (reader.next()) {
          }
        }) > 20);
}

TEST_CASE("fuzz: Mines reader survives damaged logs") {
  std::string line = "212387282 14710 29221 25178";
  for (int i = 4; i < 707; ++i) line += " " + std::to_string(i);
  CHECK(fuzz("fuzz.dat", text(line + "\n" + line + "\n"), [](const std::string& path) {
          MinesReader reader(path);
          while (reader.next()) {
          }
        }) > 20);
}

TEST_CASE("fuzz: pose graph, relations and TUM readers survive damaged files") {
  const std::string graph = "VERTEX_SE2 0 0 0 0\nVERTEX2 1 1 0 0.1\nEDGE_SE2 0 1 1 0 0.1 1 0 0 1 0 1\n"
                            "EDGE2 0 1 1 0 0.1 1 0 1 1 0 0\nODOMETRY 0 1 1 0 0 100 0 0 500 0 500\n";
  for (auto format : {PoseGraphFormat::kG2o, PoseGraphFormat::kToro, PoseGraphFormat::kIsam}) {
    CHECK(fuzz("fuzz.g2o", text(graph), [format](const std::string& path) { readPoseGraph(path, format); }) > 20);
  }
  CHECK(fuzz("fuzz.relations", text("976052905.167303 976052911.885496 -0.05 -0.12 0 0 0 -1.68\n1 2 3 4 0 0 0 1\n"),
             [](const std::string& path) { readRelations(path); }) > 20);
  CHECK(fuzz("fuzz.tum", text("# t\n1.0 0 0 0 0 0 0 1\n2.0 1 0 0 0 0 0.1 0.99\n"),
             [](const std::string& path) { readTum(path); }) > 20);
}
