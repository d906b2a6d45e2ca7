#pragma once

// What happened to one input's messages, and the innovation statistics of the fused ones.

#include <cstdint>

namespace cairn::fusion {

enum class Outcome { kFused, kRejectedGate, kRejectedInvalid, kDroppedLate, kNumericalFailure };

struct InputStats {
  int64_t received = 0;
  int64_t fused = 0;
  int64_t rejected_gate = 0;       // Mahalanobis distance above the threshold
  int64_t rejected_invalid = 0;    // NaN/inf, non-PSD covariance, nothing to fuse
  int64_t dropped_late = 0;        // older than the delay tolerance or the history
  int64_t fused_late = 0;          // late but fused in order by re-filtering
  int64_t numerical_failures = 0;  // the update would have made the estimate non-finite
  double nis_sum = 0.0;            // over fused measurements
  int64_t dof_sum = 0;             // measurement dimensions of those

  void count(Outcome outcome);
  double meanNis() const { return fused ? nis_sum / static_cast<double>(fused) : 0.0; }
  // Mean NIS per measurement dimension: about 1 when the filter is consistent.
  double meanNisPerDof() const { return dof_sum ? nis_sum / static_cast<double>(dof_sum) : 0.0; }
};

}  // namespace cairn::fusion
