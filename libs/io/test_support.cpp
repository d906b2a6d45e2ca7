#include "io/test_support.h"

#include <unistd.h>

#include <bzlib.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include "io/bag_record.h"

namespace cairn::io::testing {
namespace {

// One directory per test process, removed with everything in it when the process exits, so
// repeated test runs leave nothing behind in the temp directory.
class TempDirectory {
 public:
  TempDirectory()
      : path_(std::filesystem::temp_directory_path() / ("cairn_io_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ~TempDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDirectory(const TempDirectory&) = delete;
  TempDirectory& operator=(const TempDirectory&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

std::string tempPath(const std::string& name) {
  static const TempDirectory directory;
  return (directory.path() / name).string();
}

void putField(Bytes* out, const std::string& name, const std::string& value) {
  RosWriter w;
  w.putString(name + "=" + value);
  out->insert(out->end(), w.bytes.begin(), w.bytes.end());
}

template <class T> std::string raw(T value) { return std::string(reinterpret_cast<const char*>(&value), sizeof(T)); }

Bytes record(const std::map<std::string, std::string>& header, const Bytes& data) {
  Bytes fields;
  for (const auto& [name, value] : header) putField(&fields, name, value);
  RosWriter w;
  w.put(static_cast<uint32_t>(fields.size()));
  w.bytes.insert(w.bytes.end(), fields.begin(), fields.end());
  w.put(static_cast<uint32_t>(data.size()));
  w.bytes.insert(w.bytes.end(), data.begin(), data.end());
  return w.bytes;
}

void append(Bytes* out, const Bytes& more) { out->insert(out->end(), more.begin(), more.end()); }

Bytes connectionRecord(const BagConnectionSpec& c) {
  Bytes data;
  putField(&data, "topic", c.topic);
  putField(&data, "type", c.type);
  putField(&data, "md5sum", "0123456789abcdef0123456789abcdef");
  putField(&data, "message_definition", "");
  return record({{"op", raw<uint8_t>(bag::kConnection)}, {"conn", raw(c.conn)}, {"topic", c.topic}}, data);
}

Bytes compressBz2(const Bytes& in) {
  Bytes out(in.size() + in.size() / 100 + 600);
  unsigned size = static_cast<unsigned>(out.size());
  if (BZ2_bzBuffToBuffCompress(reinterpret_cast<char*>(out.data()), &size,
                               const_cast<char*>(reinterpret_cast<const char*>(in.data())),
                               static_cast<unsigned>(in.size()), 9, 0, 0) != BZ_OK) {
    throw std::runtime_error("bz2 compression failed");
  }
  out.resize(size);
  return out;
}

}  // namespace

std::string writeTempFile(const std::string& name, const std::string& bytes) {
  const std::string path = tempPath(name);
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

std::string writeTempFile(const std::string& name, const Bytes& bytes) {
  return writeTempFile(name, std::string(bytes.begin(), bytes.end()));
}

std::string writeTempGzip(const std::string& name, const std::string& text) {
  const std::string path = tempPath(name);
  gzFile gz = gzopen(path.c_str(), "wb");
  gzwrite(gz, text.data(), static_cast<unsigned>(text.size()));
  gzclose(gz);
  return path;
}

Bytes readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), {});
}

RosWriter& RosWriter::putString(const std::string& s) {
  put(static_cast<uint32_t>(s.size()));
  bytes.insert(bytes.end(), s.begin(), s.end());
  return *this;
}

RosWriter& RosWriter::putHeader(const ros::Header& h) {
  put(h.seq).put(static_cast<uint32_t>(h.stamp_ns / 1000000000)).put(static_cast<uint32_t>(h.stamp_ns % 1000000000));
  return putString(h.frame_id);
}

Bytes encode(const ros::LaserScan& s) {
  RosWriter w;
  w.putHeader(s.header).put(s.angle_min).put(s.angle_max).put(s.angle_increment).put(s.time_increment);
  w.put(s.scan_time).put(s.range_min).put(s.range_max).putVector(s.ranges).putVector(s.intensities);
  return w.bytes;
}

Bytes encode(const ros::Odometry& o) {
  RosWriter w;
  w.putHeader(o.header).putString(o.child_frame_id);
  w.put(o.position).put(o.orientation).put(o.pose_covariance);
  w.put(o.linear_velocity).put(o.angular_velocity).put(o.twist_covariance);
  return w.bytes;
}

Bytes encode(const ros::Imu& m) {
  RosWriter w;
  w.putHeader(m.header).put(m.orientation).put(m.orientation_covariance).put(m.angular_velocity);
  w.put(m.angular_velocity_covariance).put(m.linear_acceleration).put(m.linear_acceleration_covariance);
  return w.bytes;
}

Bytes encode(const ros::NavSatFix& f) {
  RosWriter w;
  w.putHeader(f.header).put(f.status).put(f.service).put(f.latitude).put(f.longitude).put(f.altitude);
  w.put(f.position_covariance).put(f.position_covariance_type);
  return w.bytes;
}

Bytes encode(const ros::TfMessage& tf) {
  RosWriter w;
  w.put(static_cast<uint32_t>(tf.size()));
  for (const auto& t : tf) w.putHeader(t.header).putString(t.child_frame_id).put(t.translation).put(t.rotation);
  return w.bytes;
}

Bytes makeBag(const std::vector<BagConnectionSpec>& connections, const std::vector<BagMessageSpec>& messages,
              const std::string& compression, size_t messages_per_chunk) {
  const std::string magic = "#ROSBAG V2.0\n";
  Bytes bag(magic.begin(), magic.end());
  append(&bag, record({{"op", raw<uint8_t>(bag::kBagHeader)}}, Bytes(16, ' ')));
  for (size_t first = 0; first < messages.size(); first += messages_per_chunk) {
    Bytes inner;
    for (const auto& c : connections) append(&inner, connectionRecord(c));
    for (size_t i = first; i < std::min(messages.size(), first + messages_per_chunk); ++i) {
      const auto& m = messages[i];
      const uint64_t time = static_cast<uint64_t>(m.time_ns / 1000000000) |
                            (static_cast<uint64_t>(m.time_ns % 1000000000) << 32);
      append(&inner, record({{"op", raw<uint8_t>(bag::kMessageData)}, {"conn", raw(m.conn)}, {"time", raw(time)}},
                            m.data));
    }
    const Bytes data = compression == "bz2" ? compressBz2(inner) : inner;
    append(&bag, record({{"op", raw<uint8_t>(bag::kChunk)},
                         {"compression", compression},
                         {"size", raw(static_cast<uint32_t>(inner.size()))}},
                        data));
    append(&bag, record({{"op", raw<uint8_t>(bag::kIndexData)}, {"ver", raw<uint32_t>(1)}}, Bytes(12, 0)));
  }
  for (const auto& c : connections) append(&bag, connectionRecord(c));
  return bag;
}

std::vector<RecordSpan> recordSpans(const Bytes& bag) {
  std::vector<RecordSpan> spans;
  size_t at = 13;
  bag::Record record;
  std::string error;
  while (bag::parseRecord(bag.data(), bag.size(), at, &record, &error) == bag::ParseStatus::kOk) {
    spans.push_back({at, record.data_offset, record.op});
    at = record.end;
  }
  return spans;
}

std::vector<RecordSpan> chunkSpans(const Bytes& bag) {
  std::vector<RecordSpan> chunks;
  for (const auto& span : recordSpans(bag)) {
    if (span.op == bag::kChunk) chunks.push_back(span);
  }
  return chunks;
}

}  // namespace cairn::io::testing
