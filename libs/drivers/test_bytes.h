#pragma once

// Byte-stream helpers shared by the protocol tests.

#include <cstdint>
#include <random>
#include <vector>

namespace cairn::drivers::testing {

inline std::vector<uint8_t> randomBytes(std::mt19937& rng, size_t n) {
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<uint8_t> out(n);
  for (auto& b : out) b = static_cast<uint8_t>(byte(rng));
  return out;
}

inline void append(std::vector<uint8_t>& to, const std::vector<uint8_t>& from) {
  to.insert(to.end(), from.begin(), from.end());
}

}  // namespace cairn::drivers::testing
