#pragma once

// Checking options built in code (tests, benches, calibration) as loading checks a file.

#include <cmath>
#include <string>
#include <type_traits>
#include <utility>

#include "core/options.h"

namespace cairn::options {

// Checks options built in code (tests, benches, calibration) as loading checks a file:
// every visit() constraint, finite numbers (also in lists) and each struct's isValid().
// Components call it where they are constructed (as Ceres checks Solver::Options in
// Solve), so no path around the YAML reader skips the checks.
class Checker {
 public:
  explicit Checker(std::string path = "") : path_(std::move(path)) {}

  template <class T, class C = NoConstraint>
  void operator()(const char* key, const T& value, const C& constraint = C()) {
    const std::string path = path_.empty() ? std::string(key) : path_ + "." + key;
    checkValue(value, path);
    if (auto problem = constraint.check(value)) throw Error(path + ": " + *problem);
  }

  template <class T> static void checkValue(const T& value, const std::string& path) {
    if constexpr (detail::HasVisit<T>::value) {
      Checker nested(path);
      const_cast<T&>(value).visit(nested);  // visit() only reads through a Checker
      if constexpr (detail::HasIsValid<T>::value) {
        std::string error;
        if (!value.isValid(&error)) throw Error((path.empty() ? "" : path + ": ") + error);
      }
    } else if constexpr (detail::IsVector<T>::value) {
      for (size_t i = 0; i < value.size(); ++i) checkValue(value[i], path + "[" + std::to_string(i) + "]");
    } else if constexpr (std::is_same_v<T, XyYaw>) {
      checkValue(value.x, path + "[0]");
      checkValue(value.y, path + "[1]");
      checkValue(value.yaw, path + "[2]");
    } else if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(value)) throw Error(path + ": expected a finite number");
    }
  }

 private:
  std::string path_;
};

// Throws Error "`what`: key.path: reason" for options that a config file with the same values
// would have been refused for.
template <class T> void check(const T& options, const std::string& what) {
  try {
    Checker::checkValue(options, "");
  } catch (const Error& e) {
    throw Error(what + ": " + e.what());
  }
}
// check(), then the options: for constructors' member initializers.
template <class T> const T& checked(const T& options, const std::string& what) {
  check(options, what);
  return options;
}

}  // namespace cairn::options
