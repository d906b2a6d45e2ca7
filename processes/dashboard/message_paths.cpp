#include "message_paths.h"

#include <cctype>

namespace cairn::dashboard {
namespace {

bool isNumber(bus::Primitive p) { return p != bus::Primitive::kString && p != bus::Primitive::kStruct; }
bool isByteArray(const bus::LcmField& f) {
  return !f.dimensions.empty() && (f.type == bus::Primitive::kByte || f.type == bus::Primitive::kInt8);
}

void listFields(const bus::LcmStruct& type, const std::string& prefix, int max_elements, int depth, FieldList* out) {
  if (depth > 8) return;
  for (const bus::LcmField& f : type.fields) {
    if (isByteArray(f) || f.type == bus::Primitive::kString) continue;
    // Every combination of listed indices, one dimension after the other.
    std::vector<std::string> heads{prefix + f.name};
    std::string shape = prefix + f.name;
    for (const bus::LcmDimension& d : f.dimensions) {
      const int64_t n = d.variable ? 1 : std::min<int64_t>(d.size, max_elements);
      shape += "[" + (d.variable ? d.field : std::to_string(d.size)) + "]";
      std::vector<std::string> next;
      for (const std::string& head : heads) {
        for (int64_t i = 0; i < n; ++i) next.push_back(head + "[" + std::to_string(i) + "]");
      }
      heads.swap(next);
    }
    if (!f.dimensions.empty()) out->arrays.push_back(shape);
    for (const std::string& head : heads) {
      if (f.type == bus::Primitive::kStruct) {
        listFields(*f.nested, head + ".", max_elements, depth + 1, out);
      } else if (isNumber(f.type)) {
        out->paths.push_back(head);
      }
    }
  }
}

}  // namespace

FieldList numericFields(const bus::LcmStruct& type, int max_elements) {
  FieldList list;
  listFields(type, "", max_elements, 0, &list);
  return list;
}

bool isNumericPath(const bus::LcmStruct& root, const std::string& path, std::string* error) {
  const bus::LcmStruct* type = &root;
  size_t at = 0;
  while (true) {
    size_t end = at;
    while (end < path.size() && (std::isalnum(static_cast<unsigned char>(path[end])) || path[end] == '_')) ++end;
    const std::string name = path.substr(at, end - at);
    const bus::LcmField* field = nullptr;
    for (const auto& f : type->fields) {
      if (f.name == name) field = &f;
    }
    if (!field) {
      *error = "no field '" + name + "' in " + type->name;
      return false;
    }
    at = end;
    for (const bus::LcmDimension& d : field->dimensions) {
      const size_t close = path.find(']', at);
      if (at >= path.size() || path[at] != '[' || close == std::string::npos) {
        *error = field->name + " is an array: give an index, e.g. " + field->name + "[0]";
        return false;
      }
      const std::string digits = path.substr(at + 1, close - at - 1);
      if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) {
        *error = "bad index '" + digits + "'";
        return false;
      }
      if (!d.variable && std::stoll(digits) >= d.size) {
        *error = field->name + " has " + std::to_string(d.size) + " elements";
        return false;
      }
      at = close + 1;
    }
    if (isByteArray(*field)) {
      *error = field->name + " is a byte array";
      return false;
    }
    if (field->type != bus::Primitive::kStruct) {
      if (at != path.size()) {
        *error = "'" + path.substr(0, at) + "' is a " + field->type_name + ", nothing is inside it";
        return false;
      }
      if (!isNumber(field->type)) {
        *error = field->name + " is a string";
        return false;
      }
      return true;
    }
    if (at >= path.size() || path[at] != '.') {
      *error = "'" + path.substr(0, at) + "' is a " + field->nested->name + ": name one of its fields";
      return false;
    }
    type = field->nested;
    ++at;
  }
}

void NumericLeaves::beginStruct(const bus::LcmStruct&) {
  element();
  stack_.push_back(Level{});
}

void NumericLeaves::beginArray(int64_t) {
  element();
  Level level;
  level.array = true;
  stack_.push_back(level);
}

void NumericLeaves::leaf(double value) {
  element();
  callback_(path(), value);
}

std::string NumericLeaves::path() const {
  std::string text;
  for (const Level& level : stack_) {
    if (level.array) {
      text += "[" + std::to_string(level.index) + "]";
    } else if (level.name) {
      if (!text.empty()) text += '.';
      text += *level.name;
    }
  }
  return text;
}

}  // namespace cairn::dashboard
