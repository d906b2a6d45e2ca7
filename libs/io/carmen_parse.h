#pragma once

// Parsers of single CARMEN lines, already split into tokens (tokens[0] is the tag).
// Each returns the record or an error saying which field is wrong.

#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "io/carmen_records.h"

namespace cairn::io::carmen {

template <class T> using Parsed = std::variant<T, std::string>;  // record or error

using Tokens = std::vector<std::string_view>;

Parsed<CarmenLaser> parseFlaser(const Tokens& tokens);      // FLASER, RLASER
Parsed<CarmenLaser> parseRobotLaser(const Tokens& tokens);  // ROBOTLASER1, ROBOTLASER2
Parsed<CarmenLaser> parseRawLaser(const Tokens& tokens);    // RAWLASER1 .. RAWLASER4
Parsed<CarmenOdom> parseOdom(const Tokens& tokens);
Parsed<CarmenParam> parseParam(const Tokens& tokens);

}  // namespace cairn::io::carmen
