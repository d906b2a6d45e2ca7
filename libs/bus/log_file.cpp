#include "bus/log_file.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <stdexcept>

namespace cairn::bus {
namespace {

constexpr uint32_t kSyncWord = 0xEDA1DA01;
constexpr int32_t kMaxChannelLength = 1024;
constexpr int64_t kHeaderSize = 4 + 8 + 8 + 4 + 4;

uint64_t readBigEndian(const uint8_t* p, int n) {
  uint64_t value = 0;
  for (int i = 0; i < n; ++i) value = (value << 8) | p[i];
  return value;
}

void writeBigEndian(uint8_t* p, uint64_t value, int n) {
  for (int i = n - 1; i >= 0; --i) {
    p[i] = static_cast<uint8_t>(value & 0xff);
    value >>= 8;
  }
}

}  // namespace

LogReader::LogReader(const std::string& path) : path_(path), file_(std::fopen(path.c_str(), "rb")) {
  if (!file_) throw std::runtime_error(path + ": cannot open log: " + std::strerror(errno));
  std::fseek(file_, 0, SEEK_END);
  file_size_ = std::ftell(file_);
  std::fseek(file_, 0, SEEK_SET);
}

LogReader::~LogReader() {
  if (file_) std::fclose(file_);
}

bool LogReader::readExact(void* out, size_t n) {
  const size_t got = std::fread(out, 1, n, file_);
  offset_ += static_cast<int64_t>(got);
  return got == n;
}

void LogReader::seek(int64_t offset) {
  offset_ = std::clamp<int64_t>(offset, 0, file_size_);
  std::fseek(file_, static_cast<long>(offset_), SEEK_SET);
}

void LogReader::problem(int64_t at, const std::string& what) {
  problems_.push_back(path_ + ": byte " + std::to_string(at) + ": " + what);
}

std::optional<LogEvent> LogReader::next() {
  while (true) {
    const int64_t event_start = offset_;
    if (event_start >= file_size_) return std::nullopt;

    // Find the sync word, stepping over damaged bytes one at a time.
    uint8_t sync[4];
    if (!readExact(sync, 4)) {
      skipped_bytes_ += offset_ - event_start;
      problem(event_start, "truncated event (" + std::to_string(offset_ - event_start) + " trailing bytes)");
      return std::nullopt;
    }
    int64_t skipped = 0;
    while (readBigEndian(sync, 4) != kSyncWord) {
      std::memmove(sync, sync + 1, 3);
      if (!readExact(sync + 3, 1)) {
        skipped_bytes_ += offset_ - event_start;
        problem(event_start, "no event in the last " + std::to_string(offset_ - event_start) + " bytes");
        return std::nullopt;
      }
      ++skipped;
    }
    if (skipped > 0) {
      skipped_bytes_ += skipped;
      problem(event_start, "skipped " + std::to_string(skipped) + " bytes that are not an event");
    }

    const int64_t header_start = offset_ - 4;
    std::array<uint8_t, kHeaderSize - 4> header{};
    if (!readExact(header.data(), header.size())) {
      skipped_bytes_ += offset_ - header_start;
      problem(header_start, "truncated event header");
      return std::nullopt;
    }
    LogEvent event;
    event.event_number = static_cast<int64_t>(readBigEndian(header.data(), 8));
    event.utime = static_cast<Utime>(readBigEndian(header.data() + 8, 8));
    const auto channel_length = static_cast<int32_t>(readBigEndian(header.data() + 16, 4));
    const auto data_length = static_cast<int32_t>(readBigEndian(header.data() + 20, 4));
    const int64_t remaining = file_size_ - offset_;
    if (channel_length <= 0 || channel_length > kMaxChannelLength || data_length < 0) {
      // A damaged header: resume the search for a sync word just after this one.
      problem(header_start, "bad event header (channel length " + std::to_string(channel_length) +
                                ", data length " + std::to_string(data_length) + ")");
      skipped_bytes_ += 4;
      std::fseek(file_, header_start + 4, SEEK_SET);
      offset_ = header_start + 4;
      continue;
    }
    if (channel_length + static_cast<int64_t>(data_length) > remaining) {
      skipped_bytes_ += file_size_ - header_start;
      problem(header_start, "truncated event: needs " + std::to_string(channel_length + int64_t{data_length}) +
                                " bytes, " + std::to_string(remaining) + " left");
      std::fseek(file_, 0, SEEK_END);
      offset_ = file_size_;
      return std::nullopt;
    }
    event.channel.resize(static_cast<size_t>(channel_length));
    event.data.resize(static_cast<size_t>(data_length));
    readExact(event.channel.data(), event.channel.size());
    readExact(event.data.data(), event.data.size());
    return event;
  }
}

LogWriter::LogWriter(const std::string& path) : path_(path), file_(std::fopen(path.c_str(), "wb")) {
  if (!file_) throw std::runtime_error(path + ": cannot create log: " + std::strerror(errno));
}

LogWriter::~LogWriter() {
  if (file_) std::fclose(file_);
}

void LogWriter::write(Utime utime, const std::string& channel, const void* data, size_t size) {
  uint8_t header[kHeaderSize];
  writeBigEndian(header, kSyncWord, 4);
  writeBigEndian(header + 4, static_cast<uint64_t>(next_event_++), 8);
  writeBigEndian(header + 12, static_cast<uint64_t>(utime), 8);
  writeBigEndian(header + 20, channel.size(), 4);
  writeBigEndian(header + 24, size, 4);
  if (std::fwrite(header, 1, sizeof header, file_) != sizeof header ||
      std::fwrite(channel.data(), 1, channel.size(), file_) != channel.size() ||
      std::fwrite(data, 1, size, file_) != size) {
    throw std::runtime_error(path_ + ": write failed: " + std::strerror(errno));
  }
  bytes_ += static_cast<int64_t>(sizeof header + channel.size() + size);
}

void LogWriter::flush() { std::fflush(file_); }

void LogWriter::sync() {
  if (std::fflush(file_) != 0 || ::fdatasync(::fileno(file_)) != 0) {
    throw std::runtime_error(path_ + ": write failed: " + std::strerror(errno));
  }
}

}  // namespace cairn::bus
