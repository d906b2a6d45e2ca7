#pragma once

// Helpers for the io tests only: temporary files, ROS serialisation, and a small bag
// writer that produces the record layout rosbag writes.

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "io/ros_messages.h"

namespace cairn::io::testing {

using Bytes = std::vector<uint8_t>;

// Writes `bytes` to a fresh file in this test process's temp directory (removed when the
// process exits) and returns its path.
std::string writeTempFile(const std::string& name, const std::string& bytes);
std::string writeTempFile(const std::string& name, const Bytes& bytes);
std::string writeTempGzip(const std::string& name, const std::string& text);
Bytes readFile(const std::string& path);

class RosWriter {
 public:
  template <class T> RosWriter& put(T value) {
    const auto* p = reinterpret_cast<const uint8_t*>(&value);
    bytes.insert(bytes.end(), p, p + sizeof(T));
    return *this;
  }
  RosWriter& putString(const std::string& s);
  template <class T> RosWriter& putVector(const std::vector<T>& values) {
    put(static_cast<uint32_t>(values.size()));
    for (const T& v : values) put(v);
    return *this;
  }
  RosWriter& putHeader(const ros::Header& h);
  Bytes bytes;
};

Bytes encode(const ros::LaserScan& scan);
Bytes encode(const ros::Odometry& odom);
Bytes encode(const ros::Imu& imu);
Bytes encode(const ros::NavSatFix& fix);
Bytes encode(const ros::TfMessage& tf);

struct BagMessageSpec {
  uint32_t conn;
  int64_t time_ns;
  Bytes data;
};

struct BagConnectionSpec {
  uint32_t conn;
  std::string topic;
  std::string type;
};

// A v2.0 bag: header, one chunk per `messages_per_chunk` messages (each chunk starts
// with the connection records), then the connection records again as an index.
Bytes makeBag(const std::vector<BagConnectionSpec>& connections, const std::vector<BagMessageSpec>& messages,
              const std::string& compression, size_t messages_per_chunk);

struct RecordSpan {
  size_t start = 0;        // of the record
  size_t data_offset = 0;  // of its data
  uint8_t op = 0;
};
// The top-level records of an intact bag, in file order.
std::vector<RecordSpan> recordSpans(const Bytes& bag);
// The chunk records among them.
std::vector<RecordSpan> chunkSpans(const Bytes& bag);

}  // namespace cairn::io::testing
