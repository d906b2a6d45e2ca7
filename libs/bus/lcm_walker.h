#pragma once

// Walks the bytes of one encoded LCM message against its schema (lcm_schema.h), without
// the generated class: every array count is checked against the bytes that remain before
// anything is read, so no input can make the walk (or the decode that follows it)
// allocate more than the message's own size; every string length and the total length
// must agree with the message. A visitor sees the values as they are read.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "bus/lcm_schema.h"

namespace cairn::bus {

class LcmVisitor {
 public:
  virtual ~LcmVisitor() = default;
  virtual void beginStruct(const LcmStruct& type) { (void)type; }
  virtual void endStruct() {}
  virtual void field(const LcmField& field) { (void)field; }
  virtual void beginArray(int64_t count) { (void)count; }
  virtual void endArray() {}
  virtual void integer(int64_t value) { (void)value; }
  virtual void real(double value) { (void)value; }
  virtual void boolean(bool value) { (void)value; }
  virtual void text(std::string_view value) { (void)value; }
  // The innermost dimension of a byte or int8 array, whole.
  virtual void bytes(const uint8_t* data, size_t size) {
    (void)data;
    (void)size;
  }
};

struct LcmWalk {
  const LcmStruct* type = nullptr;  // from the fingerprint; null when unknown
  bool malformed = false;           // unknown fingerprint, a count or length beyond the bytes, trailing bytes
  std::string problem;              // what was malformed, or the first non-finite field ("ranges_m[3]: nan")
  bool non_finite = false;          // a float or double not marked @nonfinite was NaN or infinite
  bool ok() const { return !malformed && !non_finite; }
};

// Walks one message (fingerprint first). A malformed message stops the walk where it
// breaks; a non-finite value is noted and the walk goes on.
LcmWalk walkLcm(const LcmSchemas& schemas, const void* data, size_t size, LcmVisitor* visitor = nullptr);

// The message's utime (the first field after the fingerprint), when its type has one.
bool readUtime(const void* data, size_t size, int64_t* utime);

}  // namespace cairn::bus
