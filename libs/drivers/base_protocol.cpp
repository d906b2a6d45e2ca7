#include "drivers/base_protocol.h"

#include <algorithm>
#include <cstring>

#include "drivers/byte_io.h"
#include "drivers/crc16.h"

namespace cairn::drivers::base {
namespace {

struct Payload {
  uint8_t type;
  std::vector<uint8_t> bytes;
};

Payload payloadOf(const Message& message) {
  Payload p{0, {}};
  if (const auto* m = std::get_if<SetPwm>(&message)) {
    p.type = kSetPwm;
    putI16(p.bytes, m->left);
    putI16(p.bytes, m->right);
    putU16(p.bytes, m->watchdog_ms);
  } else if (std::holds_alternative<Stop>(message)) {
    p.type = kStop;
  } else if (std::holds_alternative<GetInfo>(message)) {
    p.type = kGetInfo;
  } else if (const auto* t = std::get_if<Telemetry>(&message)) {
    p.type = kTelemetry;
    putU32(p.bytes, t->device_time_ms);
    putI32(p.bytes, t->left_ticks);
    putI32(p.bytes, t->right_ticks);
    putI16(p.bytes, t->left_current_ma);
    putI16(p.bytes, t->right_current_ma);
    putI16(p.bytes, t->left_pwm);
    putI16(p.bytes, t->right_pwm);
    p.bytes.push_back(t->flags);
  } else if (const auto* i = std::get_if<Info>(&message)) {
    p.type = kInfo;
    putU16(p.bytes, i->protocol_version);
    putU16(p.bytes, i->ticks_per_revolution);
    putU16(p.bytes, i->telemetry_rate_hz);
    for (size_t k = 0; k < 16; ++k) p.bytes.push_back(k < i->name.size() ? static_cast<uint8_t>(i->name[k]) : 0);
  }
  return p;
}

// The payload length each type requires; -1 for unknown types.
int lengthOf(uint8_t type) {
  switch (type) {
    case kSetPwm: return 6;
    case kStop: return 0;
    case kGetInfo: return 0;
    case kTelemetry: return 21;
    case kInfo: return 22;
    default: return -1;
  }
}

Message decodePayload(uint8_t type, const uint8_t* p) {
  switch (type) {
    case kSetPwm: return SetPwm{getI16(p), getI16(p + 2), getU16(p + 4)};
    case kStop: return Stop{};
    case kGetInfo: return GetInfo{};
    case kTelemetry: {
      Telemetry t;
      t.device_time_ms = getU32(p);
      t.left_ticks = getI32(p + 4);
      t.right_ticks = getI32(p + 8);
      t.left_current_ma = getI16(p + 12);
      t.right_current_ma = getI16(p + 14);
      t.left_pwm = getI16(p + 16);
      t.right_pwm = getI16(p + 18);
      t.flags = p[20];
      return t;
    }
    default: {
      Info i;
      i.protocol_version = getU16(p);
      i.ticks_per_revolution = getU16(p + 2);
      i.telemetry_rate_hz = getU16(p + 4);
      const char* name = reinterpret_cast<const char*>(p + 6);
      i.name.assign(name, strnlen(name, 16));
      return i;
    }
  }
}

}  // namespace

std::vector<uint8_t> encode(const Message& message) {
  const Payload p = payloadOf(message);
  std::vector<uint8_t> out;
  out.reserve(p.bytes.size() + 6);
  for (uint8_t b : {kSync0, kSync1, p.type, static_cast<uint8_t>(p.bytes.size())}) out.push_back(b);
  for (uint8_t b : p.bytes) out.push_back(b);  // (not insert(): GCC 12 -O3 warns falsely on it)
  putU16(out, crc16Ccitt(out.data() + 2, out.size() - 2));
  return out;
}

void FrameDecoder::drop(size_t n) {
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<long>(n));
  stamps_.erase(stamps_.begin(), stamps_.begin() + static_cast<long>(n));
}

void FrameDecoder::feed(const uint8_t* data, size_t size, Utime utime, std::vector<Frame>* out) {
  buffer_.insert(buffer_.end(), data, data + size);
  stamps_.insert(stamps_.end(), size, utime);
  while (!buffer_.empty()) {
    if (buffer_[0] != kSync0 || (buffer_.size() >= 2 && buffer_[1] != kSync1)) {
      garbage_.skip(stats_);
      drop(1);
      continue;
    }
    if (buffer_.size() < 4) return;
    const uint8_t type = buffer_[2], length = buffer_[3];
    const int want = lengthOf(type);
    if (length > kMaxPayload || (want >= 0 && want != length)) {
      garbage_.skip(stats_);
      drop(1);
      continue;
    }
    const size_t total = 4u + length + 2u;
    if (buffer_.size() < total) return;
    const uint16_t crc = getU16(&buffer_[4 + length]);
    if (crc != crc16Ccitt(&buffer_[2], 2u + length)) {
      ++stats_.checksum_errors;
      garbage_.absorb();
      drop(1);
      continue;
    }
    garbage_.good();
    if (want < 0) {
      ++unknown_types_;
    } else {
      out->push_back(Frame{decodePayload(type, &buffer_[4]), stamps_[0]});
      ++stats_.frames;
    }
    drop(total);
  }
}

int64_t TickUnwrapper::update(int32_t raw) {
  if (rebase_ && last_) {
    last_ = raw;
    rebase_ = false;
    return total_;
  }
  rebase_ = false;
  if (last_) total_ += static_cast<int64_t>(static_cast<int32_t>(static_cast<uint32_t>(raw) - static_cast<uint32_t>(*last_)));
  else total_ = raw;
  last_ = raw;
  return total_;
}

}  // namespace cairn::drivers::base
