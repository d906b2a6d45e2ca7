#include "bus/input_guard.h"

#include <algorithm>
#include <limits>

#include "bus/lcm_schema.h"

namespace cairn::bus {

namespace {

// reference + lead, held at the largest stamp there is: stamps come off the bus and may be
// anything, a decoded INT64_MAX included.
Utime plusLead(Utime reference, Utime lead) {
  Utime sum = 0;
  return __builtin_add_overflow(reference, lead, &sum) ? std::numeric_limits<Utime>::max() : sum;
}

}  // namespace

StampGuard::Verdict StampGuard::check(Utime stamp, Utime now) {
  const Utime reference = have_newest_ ? std::max(newest_, now) : now;
  if (!have_newest_ && (now <= 0 || stamp <= plusLead(now, kMaxStampLeadUs))) {
    have_newest_ = true;
    newest_ = stamp;
    return Verdict::kOk;
  }
  if (stamp <= plusLead(reference, kMaxStampLeadUs)) {
    newest_ = std::max(newest_, stamp);
    candidate_count_ = 0;
    return Verdict::kOk;
  }
  // Far ahead: a new time line only once it has held for kAdoptAfter messages in a row.
  const bool continues = candidate_count_ > 0 && stamp >= candidate_ && stamp <= plusLead(candidate_, kMaxStampLeadUs);
  candidate_count_ = continues ? candidate_count_ + 1 : 1;
  candidate_ = stamp;
  if (candidate_count_ < kAdoptAfter) return Verdict::kAhead;
  have_newest_ = true;
  newest_ = stamp;
  candidate_count_ = 0;
  return Verdict::kAdopted;
}

InputCheck checkInput(const void* data, size_t size, Utime now, StampGuard* guard) {
  InputCheck check;
  const LcmWalk walk = walkLcm(LcmSchemas::cairn(), data, size);
  if (walk.malformed) {
    check.verdict = InputVerdict::kMalformed;
    check.problem = walk.problem;
    return check;
  }
  if (walk.non_finite) {
    check.verdict = InputVerdict::kNonFinite;
    check.problem = "not finite: " + walk.problem;
    return check;
  }
  if (!walk.type->has_utime || !readUtime(data, size, &check.utime)) return check;
  check.has_utime = true;
  switch (guard->check(check.utime, now)) {
    case StampGuard::Verdict::kOk:
      break;
    case StampGuard::Verdict::kAhead:
      check.verdict = InputVerdict::kStampAhead;
      check.problem = "stamp " + std::to_string(utimeToSeconds(check.utime - now)) + " s ahead of the clock";
      break;
    case StampGuard::Verdict::kAdopted:
      check.verdict = InputVerdict::kClockJump;
      check.problem = "the channel's clock jumped; following it";
      break;
  }
  return check;
}

}  // namespace cairn::bus
