#include "fusion/state.h"

namespace cairn::fusion {

const char* observableName(int observable) {
  static const char* const kNames[kObservableCount] = {"x", "y", "yaw", "vx", "vy", "yaw_rate", "ax", "ay"};
  return observable >= 0 && observable < kObservableCount ? kNames[observable] : "?";
}

}  // namespace cairn::fusion
