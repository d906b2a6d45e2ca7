#include "io/tokens.h"

#include <cerrno>
#include <cmath>
#include <cctype>
#include <cstdlib>

namespace cairn::io {

std::vector<std::string_view> splitTokens(std::string_view line) {
  std::vector<std::string_view> tokens;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
  return tokens;
}

std::optional<double> parseFinite(std::string_view token) {
  if (token.empty() || token.size() > 64) return std::nullopt;
  const std::string text(token);
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  // ERANGE for denormals is fine (CARMEN writes 1e-42); overflow to inf is not.
  if (end != text.c_str() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<int64_t> parseInteger(std::string_view token) {
  if (token.empty() || token.size() > 32) return std::nullopt;
  const std::string text(token);
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (end != text.c_str() + text.size() || errno == ERANGE) return std::nullopt;
  return value;
}

bool parseFiniteRange(const std::vector<std::string_view>& tokens, size_t first, size_t n, std::vector<double>* out) {
  out->clear();
  if (first + n > tokens.size()) return false;
  out->reserve(n);
  for (size_t i = first; i < first + n; ++i) {
    const auto value = parseFinite(tokens[i]);
    if (!value) return false;
    out->push_back(*value);
  }
  return true;
}

}  // namespace cairn::io
