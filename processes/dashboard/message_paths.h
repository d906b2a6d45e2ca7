#pragma once

// Numeric fields of any cairn message by path, as Foxglove's Plot panel names them:
// "vx_mps", "covariance[3]", "inputs[1].mean_nis", "poses[0].x_m". From the schema
// alone (lcm_schema.h), so any channel of any cairn type can be plotted.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "bus/lcm_schema.h"
#include "bus/lcm_walker.h"

namespace cairn::dashboard {

struct FieldList {
  std::vector<std::string> paths;  // scalars, and the first elements of arrays
  std::vector<std::string> arrays;  // "ranges_m[num_beams]", "covariance[64]": any index may be typed
};

// The numeric leaves of a type, arrays listed up to `max_elements` per dimension
// (variable ones with their first element only). Byte arrays are not numbers to plot.
FieldList numericFields(const bus::LcmStruct& type, int max_elements = 8);

// True when `path` names one numeric leaf of `type` (every array index given, fixed
// sizes respected); else false with *error saying what does not fit.
bool isNumericPath(const bus::LcmStruct& type, const std::string& path, std::string* error);

// Calls back with the path and value of every numeric leaf of a walked message
// (integers, floats, booleans as 0/1; not the elements of byte arrays).
class NumericLeaves : public bus::LcmVisitor {
 public:
  using Callback = std::function<void(const std::string& path, double value)>;
  explicit NumericLeaves(Callback callback) : callback_(std::move(callback)) {}

  void beginStruct(const bus::LcmStruct& type) override;
  void endStruct() override { stack_.pop_back(); }
  void field(const bus::LcmField& field) override { stack_.back().name = &field.name; }
  void beginArray(int64_t count) override;
  void endArray() override { stack_.pop_back(); }
  void integer(int64_t value) override { leaf(static_cast<double>(value)); }
  void real(double value) override { leaf(value); }
  void boolean(bool value) override { leaf(value ? 1.0 : 0.0); }
  void text(std::string_view) override { element(); }

 private:
  struct Level {
    bool array = false;
    const std::string* name = nullptr;  // the current field of a struct
    int64_t index = -1;                 // the current element of an array
  };
  void element() {
    if (!stack_.empty() && stack_.back().array) ++stack_.back().index;
  }
  void leaf(double value);
  std::string path() const;

  Callback callback_;
  std::vector<Level> stack_;
};

}  // namespace cairn::dashboard
