#pragma once

// Whitespace tokenising and strict number parsing for the text formats.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cairn::io {

std::vector<std::string_view> splitTokens(std::string_view line);

// The whole token must be a number; NaN and infinity are rejected (finite only).
std::optional<double> parseFinite(std::string_view token);
std::optional<int64_t> parseInteger(std::string_view token);

// Parses tokens[first, first + n) as finite numbers into `out`; false if any is not.
bool parseFiniteRange(const std::vector<std::string_view>& tokens, size_t first, size_t n, std::vector<double>* out);

}  // namespace cairn::io
