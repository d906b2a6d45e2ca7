#pragma once

// Bounds-checked little-endian reads over a byte buffer, as ROS serialises. Every read
// returns false instead of running past the end, so damaged input cannot crash a reader.

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace cairn::io {

class ByteCursor {
 public:
  ByteCursor(const uint8_t* data, size_t size) : data_(data), size_(size) {}

  size_t offset() const { return offset_; }
  size_t remaining() const { return size_ - offset_; }
  bool atEnd() const { return offset_ == size_; }

  template <class T> bool read(T* value) {
    if (remaining() < sizeof(T)) return false;
    std::memcpy(value, data_ + offset_, sizeof(T));  // hosts are little-endian, as ROS
    offset_ += sizeof(T);
    return true;
  }

  bool skip(size_t n) {
    if (remaining() < n) return false;
    offset_ += n;
    return true;
  }

  // A uint32 length followed by that many bytes.
  bool readString(std::string* value) {
    uint32_t n = 0;
    if (!read(&n) || remaining() < n) return false;
    value->assign(reinterpret_cast<const char*>(data_ + offset_), n);
    offset_ += n;
    return true;
  }

  // `count` elements of T; the count is checked against the bytes left before allocating.
  template <class T> bool readArray(size_t count, std::vector<T>* values) {
    if (count > remaining() / sizeof(T)) return false;
    values->resize(count);
    if (count > 0) std::memcpy(values->data(), data_ + offset_, count * sizeof(T));
    offset_ += count * sizeof(T);
    return true;
  }

  // A uint32 count followed by that many elements of T.
  template <class T> bool readVector(std::vector<T>* values) {
    uint32_t n = 0;
    return read(&n) && readArray(n, values);
  }

  template <class T, size_t N> bool readFixed(T (&values)[N]) {
    if (remaining() < sizeof(values)) return false;
    std::memcpy(values, data_ + offset_, sizeof(values));
    offset_ += sizeof(values);
    return true;
  }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t offset_ = 0;
};

}  // namespace cairn::io
