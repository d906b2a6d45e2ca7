#pragma once

// A msgpack map being written, the shape of every frame the page gets: key/value pairs
// (counted up front by the caller) after a "t" (type) field. Number arrays travel as
// little-endian float32 or float64 bytes, which the page reads as typed arrays.

#include <cstdint>
#include <string>
#include <vector>

#include <msgpack.hpp>

namespace cairn::dashboard {

class FrameWriter {
 public:
  FrameWriter(const char* type, uint32_t fields) : packer_(&buffer_) {
    packer_.pack_map(fields + 1);
    field("t", std::string(type));
  }
  template <class T> FrameWriter& field(const char* key, const T& value) {
    key_(key);
    packer_.pack(value);
    return *this;
  }
  template <class T> FrameWriter& numbers(const char* key, const std::vector<T>& values) {
    key_(key);
    bytes(values.data(), values.size() * sizeof(T));
    return *this;
  }
  FrameWriter& bytes(const char* key, const void* data, size_t size) {
    key_(key);
    bytes(data, size);
    return *this;
  }
  // For nested maps and arrays: the caller packs the value itself after the key.
  msgpack::packer<msgpack::sbuffer>& key(const char* key) {
    key_(key);
    return packer_;
  }
  msgpack::packer<msgpack::sbuffer>& packer() { return packer_; }
  std::string str() const { return std::string(buffer_.data(), buffer_.size()); }

 private:
  void key_(const char* key) { packer_.pack(std::string(key)); }
  void bytes(const void* data, size_t size) {
    packer_.pack_bin(static_cast<uint32_t>(size));
    packer_.pack_bin_body(static_cast<const char*>(data), static_cast<uint32_t>(size));
  }
  msgpack::sbuffer buffer_;
  msgpack::packer<msgpack::sbuffer> packer_;
};

// One key and value inside a nested map.
template <class T> void put(msgpack::packer<msgpack::sbuffer>& packer, const char* key, const T& value) {
  packer.pack(std::string(key));
  packer.pack(value);
}

}  // namespace cairn::dashboard
