#pragma once

// Any encoded cairn message as JSON, from its schema alone (bus/lcm_schema.h): what
// `cairn-spy echo` prints. Fields keep their .lcm names and order; floats that are not
// finite become null (JSON has no NaN); byte arrays longer than max_bytes become
// "<N bytes>".

#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

#include "bus/lcm_schema.h"

namespace cairn::spy {

using Json = nlohmann::ordered_json;

struct DecodedMessage {
  std::string type;  // "" when the fingerprint is not a cairn type's
  Json fields;       // an object; null when the message could not be walked
  std::string problem;  // why not, or a non-finite field the type does not allow
};

DecodedMessage messageJson(const bus::LcmSchemas& schemas, const void* data, size_t size, size_t max_bytes = 64);

}  // namespace cairn::spy
