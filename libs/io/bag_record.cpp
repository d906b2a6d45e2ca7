#include "io/bag_record.h"

#include <algorithm>
#include <cstring>

#include "io/byte_cursor.h"

namespace cairn::io::bag {
namespace {
constexpr uint32_t kMaxHeaderSize = 1 << 20;
}

template <class T> std::optional<T> Record::field(const std::string& name) const {
  const auto it = header.find(name);
  if (it == header.end() || it->second.size() != sizeof(T)) return std::nullopt;
  T value;
  std::memcpy(&value, it->second.data(), sizeof(T));
  return value;
}
template std::optional<uint8_t> Record::field<uint8_t>(const std::string&) const;
template std::optional<uint32_t> Record::field<uint32_t>(const std::string&) const;
template std::optional<uint64_t> Record::field<uint64_t>(const std::string&) const;

bool knownOp(uint8_t op) { return op >= kMessageData && op <= kConnection; }

bool parseFields(const uint8_t* data, size_t size, std::map<std::string, std::string>* fields) {
  fields->clear();
  ByteCursor cursor(data, size);
  while (!cursor.atEnd()) {
    std::string field;
    if (!cursor.readString(&field)) return false;
    const size_t equals = field.find('=');
    if (equals == std::string::npos || equals == 0) return false;
    (*fields)[field.substr(0, equals)] = field.substr(equals + 1);
  }
  return true;
}

ParseStatus parseRecord(const uint8_t* base, size_t size, size_t offset, Record* record, std::string* error) {
  if (offset >= size) return ParseStatus::kEnd;
  ByteCursor cursor(base + offset, size - offset);
  uint32_t header_size = 0;
  if (!cursor.read(&header_size)) {
    *error = "truncated record header length";
    return ParseStatus::kBad;
  }
  if (header_size > kMaxHeaderSize || header_size > cursor.remaining()) {
    *error = "record header length " + std::to_string(header_size) + " runs past the end";
    return ParseStatus::kBad;
  }
  if (!parseFields(base + offset + 4, header_size, &record->header)) {
    *error = "malformed record header fields";
    return ParseStatus::kBad;
  }
  const auto op = record->field<uint8_t>("op");
  if (!op) {
    *error = "record header has no op field";
    return ParseStatus::kBad;
  }
  record->op = *op;
  cursor.skip(header_size);
  uint32_t data_size = 0;
  if (!cursor.read(&data_size)) {
    *error = "truncated record data length";
    return ParseStatus::kBad;
  }
  record->data_offset = offset + cursor.offset();
  record->declared_data_size = data_size;
  record->data_size = std::min<size_t>(data_size, cursor.remaining());
  record->end = record->data_offset + record->data_size;
  return ParseStatus::kOk;
}

}  // namespace cairn::io::bag
