#include "message_json.h"

#include <cmath>
#include <vector>

#include "bus/lcm_walker.h"

namespace cairn::spy {
namespace {

// Builds the JSON tree as the walker reads the message.
class JsonBuilder : public bus::LcmVisitor {
 public:
  explicit JsonBuilder(size_t max_bytes) : max_bytes_(max_bytes) {}
  Json root;

  void beginStruct(const bus::LcmStruct&) override { stack_.push_back(attach(Json::object())); }
  void endStruct() override { stack_.pop_back(); }
  void field(const bus::LcmField& field) override { key_ = field.name; }
  void beginArray(int64_t) override { stack_.push_back(attach(Json::array())); }
  void endArray() override { stack_.pop_back(); }
  void integer(int64_t value) override { attach(value); }
  void real(double value) override { attach(std::isfinite(value) ? Json(value) : Json()); }
  void boolean(bool value) override { attach(value); }
  void text(std::string_view value) override { attach(std::string(value)); }
  void bytes(const uint8_t* data, size_t size) override {
    Json& array = *stack_.back();
    if (size > max_bytes_) {
      array = "<" + std::to_string(size) + " bytes>";
      return;
    }
    for (size_t i = 0; i < size; ++i) array.push_back(data[i]);
  }

 private:
  // Puts a value where the walk is (the root, a struct's current field, the next element).
  Json* attach(Json value) {
    if (stack_.empty()) {
      root = std::move(value);
      return &root;
    }
    Json& parent = *stack_.back();
    if (parent.is_array()) {
      parent.push_back(std::move(value));
      return &parent.back();
    }
    parent[key_] = std::move(value);
    return &parent[key_];
  }

  size_t max_bytes_;
  std::vector<Json*> stack_;  // pointers stay valid: a container is only appended to while it is on top
  std::string key_;
};

}  // namespace

DecodedMessage messageJson(const bus::LcmSchemas& schemas, const void* data, size_t size, size_t max_bytes) {
  JsonBuilder builder(max_bytes);
  const bus::LcmWalk walk = bus::walkLcm(schemas, data, size, &builder);
  DecodedMessage out;
  out.type = walk.type ? walk.type->name : "";
  out.problem = walk.problem;
  if (!walk.malformed) out.fields = std::move(builder.root);
  return out;
}

}  // namespace cairn::spy
