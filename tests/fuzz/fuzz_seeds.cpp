// Seeds for the fuzz targets that the recordings cannot give directly (scripts/fuzz.sh):
//   fuzz_seeds lcm-types DIR           one encoded message of every cairn LCM type
//   fuzz_seeds lcm-events LOG DIR N    the data of the first N events of each channel of an LCM log
//   fuzz_seeds log-slice LOG OUT N     the first N events of each channel of an LCM log, as a log
//   fuzz_seeds bag IN.bag OUT N COMP   the first N messages of each connection of a bag, as a
//                                      small whole bag (COMP: none or bz2)

#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "bus/log_file.h"
#include "fuzz_lcm_types.h"
#include "io/bag_reader.h"
#include "io/test_support.h"

namespace {

void write(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                              static_cast<std::streamsize>(bytes.size()));
}

template <class Msg> std::vector<uint8_t> encoded(Msg msg) {
  std::vector<uint8_t> bytes(static_cast<size_t>(msg.getEncodedSize()));
  msg.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

int lcmTypes(const std::string& dir) {
#define CAIRN_FUZZ_SEED(type) write(dir + "/" #type, encoded(cairn::type{}));
  CAIRN_FUZZ_FOR_EACH_LCM_TYPE(CAIRN_FUZZ_SEED)
#undef CAIRN_FUZZ_SEED
  return 0;
}

int lcmEvents(const std::string& log, const std::string& dir, int per_channel) {
  cairn::bus::LogReader reader(log);
  std::map<std::string, int> count;
  while (auto event = reader.next()) {
    const int n = count[event->channel]++;
    if (n < per_channel) write(dir + "/" + event->channel + "_" + std::to_string(n), event->data);
  }
  return 0;
}

int logSlice(const std::string& log, const std::string& out, int per_channel) {
  cairn::bus::LogReader reader(log);
  cairn::bus::LogWriter writer(out);
  std::map<std::string, int> count;
  while (auto event = reader.next()) {
    if (count[event->channel]++ < per_channel) writer.write(event->utime, event->channel, event->data.data(), event->data.size());
  }
  return 0;
}

int bag(const std::string& in, const std::string& out, int per_connection, const std::string& compression) {
  cairn::io::BagReader reader(in);
  std::vector<cairn::io::testing::BagMessageSpec> messages;
  std::map<uint32_t, int> count;
  while (auto message = reader.next()) {
    if (count[message->connection_id]++ < per_connection) {
      messages.push_back({message->connection_id, message->record_time_ns, message->data});
    }
  }
  std::vector<cairn::io::testing::BagConnectionSpec> connections;
  for (const auto& [id, c] : reader.connections()) connections.push_back({id, c.topic, c.datatype});
  write(out, cairn::io::testing::makeBag(connections, messages, compression, 8));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.size() == 2 && args[0] == "lcm-types") return lcmTypes(args[1]);
    if (args.size() == 4 && args[0] == "lcm-events") return lcmEvents(args[1], args[2], std::stoi(args[3]));
    if (args.size() == 4 && args[0] == "log-slice") return logSlice(args[1], args[2], std::stoi(args[3]));
    if (args.size() == 5 && args[0] == "bag") return bag(args[1], args[2], std::stoi(args[3]), args[4]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_seeds: %s\n", e.what());
    return 1;
  }
  std::fprintf(stderr, "usage: fuzz_seeds lcm-types DIR | lcm-events LOG DIR N | log-slice LOG OUT N | bag IN.bag OUT N none|bz2\n");
  return 2;
}
