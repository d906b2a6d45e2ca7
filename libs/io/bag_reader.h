#pragma once

// Reads the messages of a ROS bag v2.0 file (chunked, bz2 or uncompressed chunks) in
// file order, without ROS. Damage is stepped over: a record that does not parse is
// skipped up to the next record that does, a bad chunk loses only its own messages, a
// cut-off chunk keeps the messages that are complete. Each is counted in skips().

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "io/bag_record.h"
#include "io/skips.h"

namespace cairn::io {

struct BagConnection {
  uint32_t id = 0;
  std::string topic;
  std::string datatype;  // e.g. "sensor_msgs/LaserScan"
  std::string md5sum;
  std::string message_definition;
};

struct BagMessage {
  uint32_t connection_id = 0;
  std::string topic;
  std::string datatype;
  int64_t record_time_ns = 0;  // the time the recorder saw it, not the header stamp
  int64_t file_offset = 0;     // of the chunk data (or record) holding the message
  std::vector<uint8_t> data;   // ROS serialisation of the message
};

class BagReader {
 public:
  // Throws std::runtime_error naming the file when it cannot be opened or is not a v2.0 bag.
  explicit BagReader(const std::string& path);
  ~BagReader();
  BagReader(const BagReader&) = delete;
  BagReader& operator=(const BagReader&) = delete;

  std::optional<BagMessage> next();

  const std::map<uint32_t, BagConnection>& connections() const { return connections_; }
  const Skips& skips() const { return skips_; }
  int64_t offset() const { return static_cast<int64_t>(offset_); }
  int64_t fileSize() const { return static_cast<int64_t>(size_); }
  const std::string& path() const { return path_; }

 private:
  void readTopLevel();
  void resync(size_t from);
  void readChunk(const bag::Record& chunk);
  void readChunkRecords(const std::vector<uint8_t>& bytes, size_t chunk_data_offset);
  void addConnection(const bag::Record& record, const uint8_t* base, size_t at);
  void queueMessage(const bag::Record& record, const uint8_t* base, size_t at);
  void skip(const std::string& reason, size_t at, const std::string& detail = "");

  std::string path_;
  const uint8_t* data_ = nullptr;  // the whole file, memory-mapped
  size_t size_ = 0;
  size_t offset_ = 0;
  std::map<uint32_t, BagConnection> connections_;
  std::deque<BagMessage> pending_;
  Skips skips_;
};

}  // namespace cairn::io
