#include "fuzz_files.h"

#include "io/test_support.h"

namespace cairn::fuzz {

std::string writeFile(const std::string& name, std::string_view bytes) {
  return io::testing::writeTempFile(name, std::string(bytes));
}

std::string writeFile(const std::string& name, const uint8_t* data, size_t size) {
  return writeFile(name, std::string_view(reinterpret_cast<const char*>(data), size));
}

std::pair<std::string_view, std::string_view> splitAtNul(const uint8_t* data, size_t size) {
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  const size_t nul = all.find('\0');
  if (nul == std::string_view::npos) return {all, {}};
  return {all.substr(0, nul), all.substr(nul + 1)};
}

}  // namespace cairn::fuzz
