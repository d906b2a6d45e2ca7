#pragma once

// Runs one filter over the inputs in time order. Inputs that arrive late, within the
// history window and their own delay tolerance, are fused in order by re-filtering
// from a saved copy of the filter; older ones are dropped. Bad input is rejected and
// counted; a silence of more than max_gap_s or a clock jumping back resets the filter
// and says so.

#include <array>
#include <deque>
#include <memory>
#include <optional>
#include <string>

#include "fusion/filter.h"
#include "fusion/fusion_options.h"
#include "fusion/input_stats.h"
#include "fusion/observation.h"

namespace cairn::fusion {

enum class Input { kOdom = 0, kImu, kGps, kPose };
constexpr int kInputCount = 4;
const char* inputName(Input input);

struct Estimate {
  Utime utime = 0;
  StateVector x = StateVector::Zero();
  StateMatrix P = StateMatrix::Identity();
};

class Fuser {
 public:
  explicit Fuser(FusionOptions options);
  ~Fuser();

  Outcome process(Input input, const Observation& observation);
  // Counts a message of input that could not even be converted (a GPS fix without a
  // solution, say) as received and rejected.
  void reject(Input input, const std::string& reason);

  bool initialised() const { return filter_ != nullptr; }
  // The estimate extrapolated to utime (never before the newest input); nullopt before
  // the first input. Does not change the filter.
  std::optional<Estimate> estimateAt(Utime utime) const;
  const InputStats& stats(Input input) const { return stats_[static_cast<size_t>(input)]; }
  int64_t resets() const { return resets_; }
  const std::string& lastReset() const { return last_reset_; }
  const std::string& lastRejection() const { return last_rejection_; }
  const char* filterName() const;
  const Filter* filter() const { return filter_.get(); }

 private:
  struct Entry {
    Input input;
    Measurement measurement;
    Utime utime;
    Utime time_before;
    std::unique_ptr<Filter> before;
  };

  const InputOptions& optionsOf(Input input) const;
  // Predicts to utime, updates, and keeps the step in the history; nis gets the update's.
  Outcome fuseAt(Input input, const Measurement& m, Utime utime, double* nis);
  Outcome fuseLate(Input input, const Measurement& m, Utime utime, double* nis);
  void reset(Utime utime, const std::string& reason, bool keep_pose);
  void prune();

  FusionOptions options_;
  std::unique_ptr<Filter> filter_;
  Utime time_ = 0;
  std::deque<Entry> history_;
  std::array<InputStats, kInputCount> stats_{};
  int64_t resets_ = 0;
  std::string last_reset_, last_rejection_;
};

}  // namespace cairn::fusion
