#pragma once

// The cairn base protocol (libs/drivers/BASE_PROTOCOL.md): framing, message codecs and
// a streaming decoder with resynchronisation, used by the base driver and the emulator.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/time.h"
#include "drivers/decode_stats.h"

namespace cairn::drivers::base {

constexpr uint8_t kSync0 = 0xAA;
constexpr uint8_t kSync1 = 0x55;
constexpr size_t kMaxPayload = 64;
constexpr uint16_t kProtocolVersion = 1;
constexpr int16_t kFullDuty = 1000;

enum Type : uint8_t {
  kSetPwm = 0x01,
  kStop = 0x02,
  kGetInfo = 0x03,
  kTelemetry = 0x81,
  kInfo = 0x83,
};

struct SetPwm {
  int16_t left = 0, right = 0;  // 1/1000 duty
  uint16_t watchdog_ms = 0;
};
struct Stop {};
struct GetInfo {};
struct Telemetry {
  uint32_t device_time_ms = 0;
  int32_t left_ticks = 0, right_ticks = 0;
  int16_t left_current_ma = 0, right_current_ma = 0;
  int16_t left_pwm = 0, right_pwm = 0;
  uint8_t flags = 0;
};
struct Info {
  uint16_t protocol_version = kProtocolVersion;
  uint16_t ticks_per_revolution = 0;
  uint16_t telemetry_rate_hz = 0;
  std::string name;  // up to 16 characters
};

using Message = std::variant<SetPwm, Stop, GetInfo, Telemetry, Info>;

std::vector<uint8_t> encode(const Message& message);

struct Frame {
  Message message;
  Utime utime = 0;  // reception time of its first byte
};

class FrameDecoder {
 public:
  void feed(const uint8_t* data, size_t size, Utime utime, std::vector<Frame>* out);
  const DecodeStats& stats() const { return stats_; }
  int64_t unknownTypes() const { return unknown_types_; }

 private:
  void drop(size_t n);
  std::vector<uint8_t> buffer_;
  std::vector<Utime> stamps_;
  DecodeStats stats_;
  GarbageCounter garbage_;
  int64_t unknown_types_ = 0;
};

// Unwraps 32-bit tick counters into 64-bit cumulative counts.
class TickUnwrapper {
 public:
  int64_t update(int32_t raw);
  // The device restarted its counter (a reboot): continue the total from the next raw
  // value instead of jumping back.
  void rebase() { rebase_ = true; }

 private:
  std::optional<int32_t> last_;
  int64_t total_ = 0;
  bool rebase_ = false;
};

}  // namespace cairn::drivers::base
