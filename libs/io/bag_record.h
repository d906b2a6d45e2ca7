#pragma once

// One record of a ROS bag v2.0 file: <u32 header_len><header><u32 data_len><data>, the
// header being <u32 len><name=value> fields. See http://wiki.ros.org/Bags/Format/2.0.

#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace cairn::io::bag {

enum Op : uint8_t {
  kMessageData = 0x02,
  kBagHeader = 0x03,
  kIndexData = 0x04,
  kChunk = 0x05,
  kChunkInfo = 0x06,
  kConnection = 0x07,
};

struct Record {
  std::map<std::string, std::string> header;
  uint8_t op = 0;
  size_t data_offset = 0;  // into the buffer the record was parsed from
  size_t data_size = 0;    // bytes present; less than declared when cut off
  size_t declared_data_size = 0;
  size_t end = 0;          // offset just past the record

  bool truncated() const { return data_size < declared_data_size; }
  // A little-endian integer field of the header (op, conn, size, time...).
  template <class T> std::optional<T> field(const std::string& name) const;
};

enum class ParseStatus { kOk, kEnd, kBad };

// Parses the record at `offset` of `base[0, size)`. A record whose data runs past the end
// comes back kOk with truncated() set; an unreadable header is kBad with `error` set.
ParseStatus parseRecord(const uint8_t* base, size_t size, size_t offset, Record* record, std::string* error);

// Parses `<u32 len><name=value>` fields from [data, data + size); false on damage.
bool parseFields(const uint8_t* data, size_t size, std::map<std::string, std::string>* fields);

bool knownOp(uint8_t op);

}  // namespace cairn::io::bag
