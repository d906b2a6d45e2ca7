#pragma once

// The Slamtec RPLIDAR serial protocol (A1/A2/A3; protocol document LR001 v2.x) as pure
// byte codecs, used by the driver (host side) and the emulator (device side).
//
// Requests:  A5 cmd                                    (commands without payload)
//            A5 cmd size payload[size] checksum        (cmd >= 0x80; checksum = XOR of all previous bytes)
// Responses: A5 5A len:30|mode:2 (LE u32) type, then len-byte data once (mode 0) or
//            repeatedly until STOP (mode 1, scans).
//   GET_INFO   (0x50) -> type 0x04, 20 bytes: model, fw minor, fw major, hardware, serial[16]
//   GET_HEALTH (0x52) -> type 0x06, 3 bytes: status (0 good, 1 warning, 2 error), error code u16
//   SCAN       (0x20) -> type 0x81, 5-byte nodes: quality<<2 | !S<<1 | S, angle_q6<<1 | C(=1), distance_q2 u16
//   EXPRESS_SCAN (0x82, payload mode,0,0,0,0 legacy) -> type 0x82, 84-byte capsules:
//              [0] 0xA<<4 | sum[3:0], [1] 0x5<<4 | sum[7:4] (sum = XOR of bytes 2..83),
//              [2..3] start_angle_q6 | S<<15, then 16 cabins of
//              dist_angle_1 u16 (mm<<2 | dθ1[5:4]), dist_angle_2 u16, dθ1[3:0] | dθ2[3:0]<<4.
//              Sample k of capsule i is at start_i + k*(start_{i+1}-start_i)/32 - dθ_k
//              (dθ unsigned q3 degrees), so a capsule decodes when the next one arrives.
//   SET_MOTOR_PWM (0xF0, u16 pwm 0..1023; A2/A3 accessory board), STOP (0x25), RESET (0x40).
// Angles are degrees clockwise seen from above, 0 at the sensor's front mark.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/time.h"
#include "drivers/decode_stats.h"

namespace cairn::drivers::rplidar {

constexpr uint8_t kSyncByte = 0xA5;
constexpr uint8_t kSyncByte2 = 0x5A;
constexpr uint8_t kCmdStop = 0x25;
constexpr uint8_t kCmdReset = 0x40;
constexpr uint8_t kCmdScan = 0x20;
constexpr uint8_t kCmdExpressScan = 0x82;
constexpr uint8_t kCmdGetInfo = 0x50;
constexpr uint8_t kCmdGetHealth = 0x52;
constexpr uint8_t kCmdSetMotorPwm = 0xF0;

constexpr uint8_t kTypeInfo = 0x04;
constexpr uint8_t kTypeHealth = 0x06;
constexpr uint8_t kTypeScan = 0x81;
constexpr uint8_t kTypeExpressScan = 0x82;

constexpr size_t kInfoSize = 20;
constexpr size_t kHealthSize = 3;
constexpr size_t kNodeSize = 5;
constexpr size_t kCapsuleSize = 84;
constexpr int kCapsuleSamples = 32;

struct DeviceInfo {
  uint8_t model = 0;
  uint8_t firmware_minor = 0;
  uint8_t firmware_major = 0;
  uint8_t hardware = 0;
  std::array<uint8_t, 16> serial{};
  bool operator==(const DeviceInfo& o) const {
    return model == o.model && firmware_minor == o.firmware_minor && firmware_major == o.firmware_major &&
           hardware == o.hardware && serial == o.serial;
  }
};

struct Health {
  uint8_t status = 0;  // 0 good, 1 warning, 2 error (the device needs a RESET)
  uint16_t error_code = 0;
};

// One measurement as the device reports it.
struct Sample {
  double angle_deg = 0.0;    // [0, 360), clockwise
  double distance_mm = 0.0;  // 0: no return
  uint8_t quality = 0;       // standard scan only (0..63); express reports 0
  bool start = false;        // first sample of a new revolution
  Utime utime = 0;           // host reception time of the frame that carried it
};

struct Request {
  uint8_t command = 0;
  std::vector<uint8_t> payload;
};

// ---- encoders (host requests, device responses) ----
std::vector<uint8_t> encodeRequest(uint8_t command, const std::vector<uint8_t>& payload = {});
std::vector<uint8_t> encodeExpressScanRequest();
std::vector<uint8_t> encodeMotorPwmRequest(uint16_t pwm);
std::vector<uint8_t> encodeDescriptor(uint32_t length, bool multiple, uint8_t type);
std::vector<uint8_t> encodeInfo(const DeviceInfo& info);
std::vector<uint8_t> encodeHealth(const Health& health);
// Distance saturates at the 16-bit q2 range (16.38 m).
std::vector<uint8_t> encodeScanNode(const Sample& sample);
// distances_mm: 32 values (0 = no return, saturating at 16383); offsets_q3: 32 values 0..63.
std::vector<uint8_t> encodeExpressCapsule(double start_angle_deg, bool start, const std::array<uint16_t, 32>& distances_mm,
                                          const std::array<uint8_t, 32>& offsets_q3);

// ---- host side: responses from a byte stream ----
class ResponseDecoder {
 public:
  enum class Expect { kNothing, kInfo, kHealth, kScan, kExpressScan };
  struct Output {
    std::vector<Sample> samples;
    std::optional<DeviceInfo> info;
    std::optional<Health> health;
  };

  // After sending a request: the response descriptor to wait for.
  void expect(Expect what);
  Expect expecting() const { return expect_; }
  // Feeds bytes received at `utime`; appends what completed to *out.
  void feed(const uint8_t* data, size_t size, Utime utime, Output* out);
  const DecodeStats& stats() const { return stats_; }

 private:
  struct Capsule {
    double start_angle_deg;
    bool start;
    std::array<uint16_t, 32> distances_mm;
    std::array<uint8_t, 32> offsets_q3;
    Utime utime;
  };
  bool parseOne(Output* out);  // false: need more bytes
  bool parseDescriptor();
  bool parseNode(Output* out);
  bool parseCapsule(Output* out);
  void emitCapsule(const Capsule& capsule, double next_start_deg, Output* out);
  void skipByte();

  Expect expect_ = Expect::kNothing;
  bool in_payload_ = false;
  std::vector<uint8_t> buffer_;
  std::vector<Utime> stamps_;  // reception time of each buffered byte
  std::optional<Capsule> previous_capsule_;
  double previous_express_angle_ = -1.0;
  DecodeStats stats_;
  GarbageCounter garbage_;
};

// ---- device side: requests from a byte stream ----
class RequestDecoder {
 public:
  void feed(const uint8_t* data, size_t size, std::vector<Request>* out);
  const DecodeStats& stats() const { return stats_; }

 private:
  std::vector<uint8_t> buffer_;
  DecodeStats stats_;
  GarbageCounter garbage_;
};

// Express capsule fields from bytes, for tests and the decoder; false on bad sync or sum.
bool checkCapsule(const uint8_t* capsule, bool* sync_ok);

}  // namespace cairn::drivers::rplidar
