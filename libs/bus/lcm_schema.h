#pragma once

// cairn's LCM types as data: the .lcm definitions (embedded in the binary at build time)
// parsed into structs and fields, with each type's fingerprint computed as lcm-gen
// computes it, so that encoded bytes can be checked and printed without the generated
// class: by the bus guard before any decode allocates, and by cairn-spy as text.
//
// A field whose trailing comment contains "@nonfinite" may hold NaN or infinity
// (laser ranges: "no return"); every other float and double must be finite.

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace cairn::bus {

enum class Primitive { kInt8, kInt16, kInt32, kInt64, kByte, kFloat, kDouble, kString, kBoolean, kStruct };

struct LcmDimension {
  bool variable = false;  // sized by an earlier integer field
  int64_t size = 0;       // fixed size
  std::string field;      // the sizing field, when variable
};

struct LcmStruct;

struct LcmField {
  std::string name;
  std::string type_name;  // as written: "float", "pose2_t", "cairn.pose2_t"
  Primitive type = Primitive::kStruct;
  const LcmStruct* nested = nullptr;  // resolved for kStruct
  std::vector<LcmDimension> dimensions;
  bool nonfinite_ok = false;  // "@nonfinite" in the field's comment
};

struct LcmStruct {
  std::string package;
  std::string name;
  std::string file;
  std::vector<LcmField> fields;
  int64_t base_hash = 0;      // lcm-gen's member hash, before nested types are added
  int64_t fingerprint = 0;    // what getHash() returns and every message starts with
  int min_encoded_size = 0;   // bytes of the smallest valid encoding (no hash), at least 1
  bool has_utime = false;     // first field is int64_t utime
  std::string fullName() const { return package.empty() ? name : package + "." + name; }
};

// Bytes of one encoded value; a string's smallest encoding (length and NUL) is 5; 0 for kStruct.
int encodedSize(Primitive p);

class LcmSchemaError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Every struct of a set of .lcm files, resolved against each other.
class LcmSchemas {
 public:
  // Parses (file name, text) pairs; throws LcmSchemaError with file:line on bad syntax
  // or an unknown type.
  static LcmSchemas parse(const std::vector<std::pair<std::string, std::string>>& files);
  // cairn's own types, embedded at build time (parsed once).
  static const LcmSchemas& cairn();

  const LcmStruct* byFingerprint(int64_t fingerprint) const;
  // "laser_scan_t" or "cairn.laser_scan_t".
  const LcmStruct* byName(const std::string& name) const;
  const std::vector<std::unique_ptr<LcmStruct>>& all() const { return structs_; }

 private:
  std::vector<std::unique_ptr<LcmStruct>> structs_;
  std::map<int64_t, const LcmStruct*> by_fingerprint_;
  std::map<std::string, const LcmStruct*> by_name_;
};

// The .lcm texts compiled into the binary (generated: lcm_schema_texts.cpp).
const std::vector<std::pair<std::string, std::string>>& embeddedLcmTexts();

}  // namespace cairn::bus
