#pragma once

namespace cairn::mapping {

// Says yes to a fixed fraction of the calls, spread evenly and deterministically.
class FixedRatioSampler {
 public:
  explicit FixedRatioSampler(double ratio) : ratio_(ratio) {}
  // A sampler read back from a saved state.
  FixedRatioSampler(double ratio, long num_pulses, long num_samples)
      : ratio_(ratio), num_pulses_(num_pulses), num_samples_(num_samples) {}
  bool pulse() {
    ++num_pulses_;
    if (static_cast<double>(num_samples_) / num_pulses_ < ratio_) {
      ++num_samples_;
      return true;
    }
    return false;
  }
  long numPulses() const { return num_pulses_; }
  long numSamples() const { return num_samples_; }

 private:
  double ratio_;
  long num_pulses_ = 0;
  long num_samples_ = 0;
};

}  // namespace cairn::mapping
