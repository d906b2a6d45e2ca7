#pragma once

namespace cairn::mapping {

// Says yes to a fixed fraction of the calls, spread evenly and deterministically.
class FixedRatioSampler {
 public:
  explicit FixedRatioSampler(double ratio) : ratio_(ratio) {}
  bool pulse() {
    ++num_pulses_;
    if (static_cast<double>(num_samples_) / num_pulses_ < ratio_) {
      ++num_samples_;
      return true;
    }
    return false;
  }

 private:
  double ratio_;
  long num_pulses_ = 0;
  long num_samples_ = 0;
};

}  // namespace cairn::mapping
