#pragma once

// Options structs loaded from YAML. Each struct lists its keys once, in a visit():
//
//   struct ScanMatcherOptions {
//     double max_range_m = 10.0;
//     int iterations = 5;
//     template <class V> void visit(V& v) {
//       v("max_range_m", max_range_m, options::Range(0.1, 100.0));
//       v("iterations", iterations, options::AtLeast(1));
//     }
//     bool isValid(std::string* error) const;  // optional cross-field check
//   };
//
// Loading is strict: unknown, missing, duplicate, ill-typed or out-of-range keys and numbers
// that are not finite (.nan, .inf, also inside lists) throw options::Error naming the file,
// line, column, key and reason; an unknown key close to one the struct asks for names it
// ("did you mean `num_beams`?"), and an error inside an `extends:` base names that file.

#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/pose2.h"

namespace cairn::options {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Value constraints, checked after a key converts to its type.
struct NoConstraint {
  template <class T> std::optional<std::string> check(const T&) const { return std::nullopt; }
};

struct Range {
  double lo, hi;
  Range(double lo_in, double hi_in) : lo(lo_in), hi(hi_in) {}
  template <class T> std::optional<std::string> check(const T& value) const {
    if (value >= lo && value <= hi) return std::nullopt;
    std::ostringstream out;
    out << "value " << value << " is out of range [" << lo << ", " << hi << "]";
    return out.str();
  }
};

struct AtLeast {
  double lo;
  explicit AtLeast(double lo_in) : lo(lo_in) {}
  template <class T> std::optional<std::string> check(const T& value) const {
    if (value >= lo) return std::nullopt;
    std::ostringstream out;
    out << "value " << value << " must be at least " << lo;
    return out.str();
  }
};

// For std::string keys that take one of a few words.
struct OneOf {
  std::vector<std::string> words;
  OneOf(std::initializer_list<std::string> w) : words(w) {}
  std::optional<std::string> check(const std::string& value) const;
};

// For std::vector keys with a fixed length.
struct Size {
  size_t n;
  explicit Size(size_t n_in) : n(n_in) {}
  template <class T> std::optional<std::string> check(const std::vector<T>& value) const {
    if (value.size() == n) return std::nullopt;
    return "expected " + std::to_string(n) + " elements, got " + std::to_string(value.size());
  }
};

// An [x, y, yaw] option (m, m, rad: a sensor's mount, a start pose), written in YAML as a
// list of three finite numbers and used as the Pose2 it yields.
struct XyYaw {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
  Pose2 pose() const { return Pose2(x, y, yaw); }
};

namespace detail {

template <class T, class = void> struct HasVisit : std::false_type {};
template <class T>
struct HasVisit<T, std::void_t<decltype(std::declval<T&>().visit(std::declval<int&>()))>> : std::true_type {};

template <class T, class = void> struct HasIsValid : std::false_type {};
template <class T>
struct HasIsValid<T, std::void_t<decltype(std::declval<const T&>().isValid(std::declval<std::string*>()))>>
    : std::true_type {};

template <class T> struct IsVector : std::false_type {};
template <class T> struct IsVector<std::vector<T>> : std::true_type {};

template <class T> const char* typeName() {
  if constexpr (std::is_same_v<T, bool>) return "a boolean";
  else if constexpr (std::is_integral_v<T>) return "an integer";
  else if constexpr (std::is_floating_point_v<T>) return "a number";
  else if constexpr (std::is_same_v<T, std::string>) return "a string";
  else if constexpr (IsVector<T>::value) return "a list";
  else if constexpr (std::is_same_v<T, XyYaw>) return "[x, y, yaw]";
  else return "a map";
}

std::string where(const std::string& file, const YAML::Mark& mark);

// The word of `known` closest to `word` by edit distance (a swap of two neighbours counts
// as one edit), when it is close enough to be a misspelling of it; nullopt otherwise.
std::optional<std::string> closestWord(const std::string& word, const std::vector<std::string>& known);

}  // namespace detail

// The file each node of a merged configuration came from (a file and the `extends:` bases
// it lays its keys over), so that an error inside a base names the base's file and line.
// Nodes not listed are from the file that was loaded.
class Origins {
 public:
  // Lists `node` and every node under it (keys too) as coming from `file`.
  void add(const YAML::Node& node, const std::string& file);
  const std::string* fileOf(const YAML::Node& node) const;

 private:
  std::vector<std::pair<YAML::Node, std::string>> nodes_;
};

// Loads options of type T from a parsed node; `file` is used in error messages (and
// `origins` for the nodes that came from another file).
template <class T> T loadNode(const YAML::Node& node, const std::string& file, const Origins* origins = nullptr);

// Reads one YAML map into an options struct; `path` is the dotted key of `node`.
class Reader {
 public:
  Reader(std::string file, YAML::Node node, std::string path, const Origins* origins = nullptr);

  template <class T, class C = NoConstraint>
  void operator()(const char* key, T& value, const C& constraint = C()) {
    seen_.push_back(key);
    const YAML::Node child = node_[key];
    if (!child) {
      // Reported by finish(), which knows every key the struct asks for: a misspelt key
      // is then named as such, with the key it was meant to be.
      missing_.push_back(key);
      return;
    }
    read(child, join(key), value);
    if (auto problem = constraint.check(value)) fail(child, key, *problem);
  }

  // Checks that the map has every key the struct asked for and no others.
  void finish() const;

 private:
  template <class T> void read(const YAML::Node& node, const std::string& path, T& value) {
    if constexpr (HasVisitT<T>) {
      if (!node.IsMap()) failAt(node, path, "expected a map");
      Reader nested(file_, node, path, origins_);
      value.visit(nested);
      nested.finish();
      checkValid(value, node, path);
    } else if constexpr (detail::IsVector<T>::value) {
      if (!node.IsSequence()) failAt(node, path, "expected a list");
      value.clear();
      for (size_t i = 0; i < node.size(); ++i) {
        typename T::value_type element{};
        read(node[i], path + "[" + std::to_string(i) + "]", element);
        value.push_back(std::move(element));
      }
    } else if constexpr (std::is_same_v<T, XyYaw>) {
      if (!node.IsSequence() || node.size() != 3) {
        failAt(node, path, "expected [x, y, yaw], a list of three numbers (m, m, rad)");
      }
      read(node[0], path + "[0]", value.x);
      read(node[1], path + "[1]", value.y);
      read(node[2], path + "[2]", value.yaw);
    } else {
      if (!node.IsScalar()) failAt(node, path, std::string("expected ") + detail::typeName<T>());
      if (!convertScalar(node, value)) failAt(node, path, std::string("expected ") + detail::typeName<T>() + ", got '" + node.Scalar() + "'");
      if constexpr (std::is_floating_point_v<T>) {
        if (!std::isfinite(value)) failAt(node, path, "expected a finite number, got '" + node.Scalar() + "'");
      }
    }
  }

  template <class T> static constexpr bool HasVisitT = detail::HasVisit<T>::value;

  template <class T> bool convertScalar(const YAML::Node& node, T& value) {
    if constexpr (std::is_same_v<T, std::string>) {
      value = node.Scalar();
      return true;
    } else {
      // yaml-cpp happily reads 1.5 as int 1 for some types and "yes" as bool; be strict.
      if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
        const std::string& s = node.Scalar();
        if (s.find_first_of(".eE") != std::string::npos && s.find("0x") == std::string::npos) return false;
      }
      return YAML::convert<T>::decode(node, value);
    }
  }

  template <class T> void checkValid(const T& value, const YAML::Node& at, const std::string& path) {
    if constexpr (detail::HasIsValid<T>::value) {
      std::string error;
      if (!value.isValid(&error)) failAt(at, path, error);
    }
  }

  std::string join(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& reason) const {
    failAt(at, join(key), reason);
  }
  // Throws Error naming the file `at` came from, its line and column, `path` and `reason`.
  [[noreturn]] void failAt(const YAML::Node& at, const std::string& path, const std::string& reason) const;

  template <class T> friend T loadNode(const YAML::Node&, const std::string&, const Origins*);

  std::string file_;
  YAML::Node node_;
  std::string path_;
  const Origins* origins_;
  std::vector<std::string> seen_;
  std::vector<std::string> missing_;
};

// Writes an options struct back to YAML (for printing the effective configuration).
class Writer {
 public:
  template <class T, class C = NoConstraint>
  void operator()(const char* key, const T& value, const C& = C()) {
    node_[key] = toNode(value);
  }
  YAML::Node node() const { return node_; }

  template <class T> static YAML::Node toNode(const T& value) {
    if constexpr (detail::HasVisit<T>::value) {
      Writer nested;
      const_cast<T&>(value).visit(nested);
      return nested.node();
    } else if constexpr (detail::IsVector<T>::value) {
      YAML::Node list(YAML::NodeType::Sequence);
      for (const auto& element : value) list.push_back(toNode(element));
      return list;
    } else if constexpr (std::is_same_v<T, XyYaw>) {
      return toNode(std::vector<double>{value.x, value.y, value.yaw});
    } else {
      return YAML::Node(value);
    }
  }

 private:
  YAML::Node node_{YAML::NodeType::Map};
};

template <class T> T loadNode(const YAML::Node& node, const std::string& file, const Origins* origins) {
  T options;
  Reader reader(file, node, "", origins);
  reader.read(node, "", options);
  return options;
}

// Parses `text` as YAML (errors name `file`, line and column). A key given twice in one map
// is an error (YAML parsers keep the first, so an override appended at the end would be
// silently ignored).
YAML::Node parseYaml(const std::string& text, const std::string& file);
// Parses a file. A top-level `extends: BASE.yaml` (relative to the file) loads BASE
// first and lays this file's keys over it, maps merging key by key: presets name only
// what they change. `origins`, when given, learns which nodes came from a base.
YAML::Node parseYamlFile(const std::string& path, Origins* origins = nullptr);

// The whole of a regular file of at most max_bytes (not a device, a FIFO or a folder, which
// could block or never end). Throws Error naming the file.
constexpr size_t kMaxFileBytes = 16 << 20;
std::string readFile(const std::string& path, size_t max_bytes = kMaxFileBytes);

template <class T> T loadFile(const std::string& path) {
  Origins origins;
  const YAML::Node node = parseYamlFile(path, &origins);
  return loadNode<T>(node, path, &origins);
}
template <class T> T loadString(const std::string& text, const std::string& name = "<string>") {
  return loadNode<T>(parseYaml(text, name), name);
}

template <class T> std::string toYaml(const T& options) {
  YAML::Emitter out;
  out << Writer::toNode(options);
  return out.c_str();
}

}  // namespace cairn::options
