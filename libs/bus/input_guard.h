#pragma once

// The bus's one check of every message before a typed handler decodes it, so that no
// handler has to defend itself against the wire:
// - the bytes must walk cleanly against the type's schema: no array count beyond the
//   bytes that remain (nothing can make a decode allocate more than the message's size),
//   no bad string length, nothing left over;
// - floats and doubles must be finite unless the field is marked @nonfinite;
// - the stamp must not be far ahead of the channel's own time and of the bus clock. A
//   single far-future stamp is rejected and never becomes the channel's "newest", so it
//   cannot blind a consumer that drops older stamps; a clock that really jumped (a host
//   whose clock is ahead, a corrected clock) is followed once kAdoptAfter messages in a
//   row agree with the new time.

#include <cstdint>
#include <string>

#include "bus/lcm_walker.h"
#include "core/time.h"

namespace cairn::bus {

// How far a stamp may lead max(channel's newest stamp, bus clock). A live simulator
// faster than real time leads the wall clock, but only by its own step per message.
constexpr Utime kMaxStampLeadUs = 10'000'000;
constexpr int kAdoptAfter = 3;

class StampGuard {
 public:
  enum class Verdict { kOk, kAhead, kAdopted };
  // now <= 0: the bus has no clock (a test's MemoryBus); only the channel's own time counts.
  Verdict check(Utime stamp, Utime now);

 private:
  bool have_newest_ = false;
  Utime newest_ = 0;
  Utime candidate_ = 0;  // the last rejected stamp, and how many in a row agree with it
  int candidate_count_ = 0;
};

enum class InputVerdict { kOk, kMalformed, kNonFinite, kStampAhead, kClockJump };

struct InputCheck {
  InputVerdict verdict = InputVerdict::kOk;
  std::string problem;  // for the log: what was wrong, in words
  bool has_utime = false;
  Utime utime = 0;
  bool delivers() const { return verdict == InputVerdict::kOk || verdict == InputVerdict::kClockJump; }
};

// Checks one message of a channel whose stamps `guard` follows; `now` is the bus clock.
InputCheck checkInput(const void* data, size_t size, Utime now, StampGuard* guard);

}  // namespace cairn::bus
