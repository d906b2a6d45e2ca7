#include "io/bag_reader.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "io/bz2.h"

namespace cairn::io {
namespace {

constexpr char kMagic[] = "#ROSBAG V2.0\n";
constexpr size_t kMagicSize = sizeof(kMagic) - 1;
constexpr size_t kMaxChunkSize = size_t{1} << 31;

}  // namespace

BagReader::BagReader(const std::string& path) : path_(path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) throw std::runtime_error(path + ": cannot open: " + std::strerror(errno));
  struct stat info {};
  ::fstat(fd, &info);
  size_ = static_cast<size_t>(info.st_size);
  if (size_ > 0) {
    void* mapped = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
    if (mapped != MAP_FAILED) data_ = static_cast<const uint8_t*>(mapped);
  }
  ::close(fd);
  if (size_ > 0 && !data_) throw std::runtime_error(path + ": cannot map: " + std::strerror(errno));
  if (size_ < kMagicSize || std::memcmp(data_, kMagic, kMagicSize) != 0) {
    if (data_) ::munmap(const_cast<uint8_t*>(data_), size_);
    throw std::runtime_error(path + ": byte 0: not a ROS bag v2.0 (no '#ROSBAG V2.0' line)");
  }
  offset_ = kMagicSize;
}

BagReader::~BagReader() {
  if (data_) ::munmap(const_cast<uint8_t*>(data_), size_);
}

std::optional<BagMessage> BagReader::next() {
  while (pending_.empty() && offset_ < size_) readTopLevel();
  if (pending_.empty()) return std::nullopt;
  BagMessage message = std::move(pending_.front());
  pending_.pop_front();
  return message;
}

void BagReader::skip(const std::string& reason, size_t at, const std::string& detail) {
  skips_.add(reason, atByte(path_, static_cast<int64_t>(at)), detail);
}

void BagReader::readTopLevel() {
  const size_t at = offset_;
  bag::Record record;
  std::string error;
  const auto status = bag::parseRecord(data_, size_, at, &record, &error);
  if (status == bag::ParseStatus::kEnd) {
    offset_ = size_;
    return;
  }
  if (status == bag::ParseStatus::kBad) {
    skip("unreadable record", at, error);
    resync(at + 1);
    return;
  }
  offset_ = record.end;
  switch (record.op) {
    case bag::kChunk:
      readChunk(record);
      break;
    case bag::kConnection:
      addConnection(record, data_, at);
      break;
    case bag::kMessageData:
      queueMessage(record, data_, at);
      break;
    case bag::kBagHeader:
    case bag::kIndexData:
    case bag::kChunkInfo:
      if (record.truncated()) skip("truncated record", at, "op " + std::to_string(record.op));
      break;
    default:
      skip("unknown op code", at, "op " + std::to_string(record.op));
  }
}

// After damage, look for the next offset where a record with a known op parses whole.
void BagReader::resync(size_t from) {
  for (size_t at = from; at + 8 <= size_; ++at) {
    bag::Record record;
    std::string error;
    if (bag::parseRecord(data_, size_, at, &record, &error) == bag::ParseStatus::kOk && bag::knownOp(record.op) &&
        !record.truncated()) {
      offset_ = at;
      return;
    }
  }
  offset_ = size_;
}

void BagReader::readChunk(const bag::Record& chunk) {
  const size_t at = chunk.data_offset;
  const auto it = chunk.header.find("compression");
  const auto size = chunk.field<uint32_t>("size");
  if (it == chunk.header.end() || !size || *size > kMaxChunkSize) {
    skip("bad chunk header", at, "missing compression or size");
    return;
  }
  if (chunk.truncated()) skip("cut-off chunk", at, "keeping the complete messages before the cut");
  std::vector<uint8_t> bytes;
  if (it->second == "none") {
    bytes.assign(data_ + chunk.data_offset, data_ + chunk.data_offset + chunk.data_size);
  } else if (it->second == "bz2") {
    const std::string problem = decompressBz2(data_ + chunk.data_offset, chunk.data_size, *size, &bytes);
    if (!problem.empty() && !chunk.truncated()) skip("bad bz2 chunk", at, problem);
  } else {
    skip("unsupported chunk compression", at, it->second);
    return;
  }
  readChunkRecords(bytes, at);
}

void BagReader::readChunkRecords(const std::vector<uint8_t>& bytes, size_t chunk_data_offset) {
  size_t offset = 0;
  while (offset < bytes.size()) {
    bag::Record record;
    std::string error;
    const std::string where = "chunk at byte " + std::to_string(chunk_data_offset) + ", inner byte " + std::to_string(offset);
    if (bag::parseRecord(bytes.data(), bytes.size(), offset, &record, &error) != bag::ParseStatus::kOk) {
      skip("unreadable record in chunk", chunk_data_offset, where + ": " + error + "; rest of chunk dropped");
      return;
    }
    if (record.truncated()) {
      skip("truncated record in chunk", chunk_data_offset, where);
      return;
    }
    if (record.op == bag::kConnection) {
      addConnection(record, bytes.data(), chunk_data_offset);
    } else if (record.op == bag::kMessageData) {
      queueMessage(record, bytes.data(), chunk_data_offset);
    } else {
      skip("unexpected op code in chunk", chunk_data_offset, where + ": op " + std::to_string(record.op));
    }
    offset = record.end;
  }
}

void BagReader::addConnection(const bag::Record& record, const uint8_t* base, size_t at) {
  const auto id = record.field<uint32_t>("conn");
  std::map<std::string, std::string> fields;
  if (!id || record.truncated() || !bag::parseFields(base + record.data_offset, record.data_size, &fields)) {
    skip("bad connection record", at);
    return;
  }
  if (connections_.count(*id)) return;  // connections repeat in the index section
  BagConnection connection;
  connection.id = *id;
  connection.topic = record.header.count("topic") ? record.header.at("topic") : fields["topic"];
  connection.datatype = fields["type"];
  connection.md5sum = fields["md5sum"];
  connection.message_definition = fields["message_definition"];
  connections_[*id] = connection;
}

void BagReader::queueMessage(const bag::Record& record, const uint8_t* base, size_t at) {
  const auto id = record.field<uint32_t>("conn");
  const auto time = record.field<uint64_t>("time");
  if (!id || !time || record.truncated()) {
    skip("bad message record", at);
    return;
  }
  const auto connection = connections_.find(*id);
  if (connection == connections_.end()) {
    skip("message on unknown connection", at, "conn " + std::to_string(*id));
    return;
  }
  BagMessage message;
  message.connection_id = *id;
  message.topic = connection->second.topic;
  message.datatype = connection->second.datatype;
  const uint32_t sec = static_cast<uint32_t>(*time & 0xffffffffu);
  const uint32_t nsec = static_cast<uint32_t>(*time >> 32);
  message.record_time_ns = static_cast<int64_t>(sec) * 1000000000 + nsec;
  message.file_offset = static_cast<int64_t>(at);
  message.data.assign(base + record.data_offset, base + record.data_offset + record.data_size);
  pending_.push_back(std::move(message));
}

}  // namespace cairn::io
