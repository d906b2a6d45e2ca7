#include "fusion/input_stats.h"

namespace cairn::fusion {

void InputStats::count(Outcome outcome) {
  switch (outcome) {
    case Outcome::kFused: ++fused; break;
    case Outcome::kRejectedGate: ++rejected_gate; break;
    case Outcome::kRejectedInvalid: ++rejected_invalid; break;
    case Outcome::kDroppedLate: ++dropped_late; break;
    case Outcome::kNumericalFailure: ++numerical_failures; break;
  }
}

}  // namespace cairn::fusion
