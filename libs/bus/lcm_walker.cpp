#include "bus/lcm_walker.h"

#include <cmath>
#include <cstring>
#include <optional>
#include <vector>

namespace cairn::bus {
namespace {

class Walker {
 public:
  Walker(const uint8_t* data, size_t size, LcmVisitor* visitor, LcmWalk* result)
      : data_(data), size_(size), visitor_(visitor), result_(result) {}

  bool walkStruct(const LcmStruct& type, int depth) {
    if (depth > 32) return fail("nested too deep");
    if (visitor_) visitor_->beginStruct(type);
    std::vector<std::pair<const std::string*, int64_t>> sizes;  // integer fields read so far
    for (const LcmField& field : type.fields) {
      path_.emplace_back(&field, -1);
      if (visitor_) visitor_->field(field);
      if (!walkField(field, sizes, depth)) return false;
      path_.pop_back();
    }
    if (visitor_) visitor_->endStruct();
    return true;
  }

  bool finish() {
    if (pos_ != size_) return fail(std::to_string(size_ - pos_) + " bytes after the message");
    return true;
  }

 private:
  bool walkField(const LcmField& field, std::vector<std::pair<const std::string*, int64_t>>& sizes, int depth) {
    if (field.dimensions.empty()) {
      std::optional<int64_t> integer;
      if (!walkValue(field, depth, &integer)) return false;
      if (integer) sizes.emplace_back(&field.name, *integer);
      return true;
    }
    std::vector<int64_t> counts;
    std::string sized_by;  // "num_beams = 3" for the message of a failure
    for (const LcmDimension& d : field.dimensions) {
      int64_t n = d.size;
      if (d.variable) {
        n = -1;
        for (const auto& [name, value] : sizes) {
          if (*name == d.field) n = value;
        }
        sized_by += (sized_by.empty() ? "" : ", ") + d.field + " = " + std::to_string(n);
        if (n < 0) return fail(sized_by + " is negative");
      }
      counts.push_back(n);
    }
    // All elements must fit in what is left before one is read.
    const int64_t element = field.nested ? field.nested->min_encoded_size : encodedSize(field.type);
    const int64_t left = static_cast<int64_t>(size_ - pos_);
    int64_t needed = element;
    bool overflow = false;
    for (int64_t n : counts) {
      overflow = overflow || (n != 0 && needed > left / n);
      needed = overflow ? left : needed * n;
    }
    if (overflow || needed > left) {
      return fail((sized_by.empty() ? std::string("fixed size") : sized_by) + " needs " +
                  (overflow ? "more than " + std::to_string(left) : std::to_string(needed)) + " bytes, " +
                  std::to_string(left) + " left");
    }
    return walkArray(field, counts, 0, depth);
  }

  bool walkArray(const LcmField& field, const std::vector<int64_t>& counts, size_t dim, int depth) {
    const int64_t n = counts[dim];
    if (visitor_) visitor_->beginArray(n);
    const bool innermost = dim + 1 == counts.size();
    if (innermost && (field.type == Primitive::kByte || field.type == Primitive::kInt8)) {
      if (visitor_) visitor_->bytes(data_ + pos_, static_cast<size_t>(n));
      pos_ += static_cast<size_t>(n);
    } else {
      for (int64_t i = 0; i < n; ++i) {
        path_.back().second = i;
        if (innermost ? !walkValue(field, depth, nullptr) : !walkArray(field, counts, dim + 1, depth)) return false;
      }
    }
    if (visitor_) visitor_->endArray();
    return true;
  }

  bool walkValue(const LcmField& field, int depth, std::optional<int64_t>* integer_out) {
    switch (field.type) {
      case Primitive::kStruct:
        return walkStruct(*field.nested, depth + 1);
      case Primitive::kString: {
        uint64_t length = 0;
        if (!read(4, &length)) return false;
        const int64_t n = static_cast<int32_t>(length);
        if (n < 1 || static_cast<uint64_t>(n) > size_ - pos_) return fail("string length " + std::to_string(n));
        if (data_[pos_ + static_cast<size_t>(n) - 1] != 0) return fail("string without its terminating NUL");
        if (visitor_) visitor_->text(std::string_view(reinterpret_cast<const char*>(data_ + pos_), static_cast<size_t>(n - 1)));
        pos_ += static_cast<size_t>(n);
        return true;
      }
      case Primitive::kFloat:
      case Primitive::kDouble: {
        uint64_t bits = 0;
        const bool is_float = field.type == Primitive::kFloat;
        if (!read(is_float ? 4 : 8, &bits)) return false;
        double value;
        if (is_float) {
          const uint32_t b = static_cast<uint32_t>(bits);
          float f;
          std::memcpy(&f, &b, 4);
          value = f;
        } else {
          std::memcpy(&value, &bits, 8);
        }
        if (!std::isfinite(value) && !field.nonfinite_ok && !result_->non_finite) {
          result_->non_finite = true;
          result_->problem = pathText() + ": " + std::to_string(value);
        }
        if (visitor_) visitor_->real(value);
        return true;
      }
      case Primitive::kBoolean: {
        uint64_t b = 0;
        if (!read(1, &b)) return false;
        if (visitor_) visitor_->boolean(b != 0);
        return true;
      }
      default: {
        const int bytes = encodedSize(field.type);
        uint64_t raw = 0;
        if (!read(bytes, &raw)) return false;
        // Sign-extend from the field's width.
        const int shift = 64 - 8 * bytes;
        const int64_t value = static_cast<int64_t>(raw << shift) >> shift;
        if (integer_out) *integer_out = value;
        if (visitor_) visitor_->integer(value);
        return true;
      }
    }
  }

  bool read(int bytes, uint64_t* out) {
    if (size_ - pos_ < static_cast<size_t>(bytes)) return fail("message ends inside a field");
    uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v = (v << 8) | data_[pos_ + static_cast<size_t>(i)];
    pos_ += static_cast<size_t>(bytes);
    *out = v;
    return true;
  }

  std::string pathText() const {
    std::string text;
    for (const auto& [f, index] : path_) {
      text += (text.empty() ? "" : ".") + f->name + (index >= 0 ? "[" + std::to_string(index) + "]" : "");
    }
    return text;
  }

  bool fail(const std::string& what) {
    result_->malformed = true;
    result_->problem = (path_.empty() ? std::string() : pathText() + ": ") + what;
    return false;
  }

  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
  LcmVisitor* visitor_;
  LcmWalk* result_;
  std::vector<std::pair<const LcmField*, int64_t>> path_;  // field, element index (-1: not an array)
};

}  // namespace

bool readUtime(const void* data, size_t size, int64_t* utime) {
  if (size < 16) return false;
  const auto* bytes = static_cast<const uint8_t*>(data);
  uint64_t v = 0;
  for (size_t i = 8; i < 16; ++i) v = (v << 8) | bytes[i];
  *utime = static_cast<int64_t>(v);
  return true;
}

LcmWalk walkLcm(const LcmSchemas& schemas, const void* data, size_t size, LcmVisitor* visitor) {
  LcmWalk result;
  const auto* bytes = static_cast<const uint8_t*>(data);
  if (size < 8) {
    result.malformed = true;
    result.problem = "shorter than a fingerprint";
    return result;
  }
  uint64_t fingerprint = 0;
  for (size_t i = 0; i < 8; ++i) fingerprint = (fingerprint << 8) | bytes[i];
  result.type = schemas.byFingerprint(static_cast<int64_t>(fingerprint));
  if (!result.type) {
    result.malformed = true;
    result.problem = "unknown type fingerprint";
    return result;
  }
  Walker walker(bytes + 8, size - 8, visitor, &result);
  if (walker.walkStruct(*result.type, 0)) walker.finish();
  return result;
}

}  // namespace cairn::bus
