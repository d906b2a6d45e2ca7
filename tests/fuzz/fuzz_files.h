#pragma once

// What every fuzz target shares: the libFuzzer entry point, and files for readers that
// take a path: in one directory per process under $TMPDIR (scripts/fuzz.sh sets it to
// /dev/shm), rewritten for every input and removed when the process exits.

#include <cstddef>
#include <cstdint>
#include <stdexcept>  // the targets catch what readers throw at files they refuse
#include <string>
#include <string_view>
#include <utility>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace cairn::fuzz {

// Writes `bytes` to NAME in the process's fuzz directory and returns its path.
std::string writeFile(const std::string& name, std::string_view bytes);
std::string writeFile(const std::string& name, const uint8_t* data, size_t size);

// The input split at its first NUL byte: (before, after). Text formats never hold NUL,
// so a target that needs two files (a YAML and its image, a config and its base) takes
// them from one input this way. No NUL: (all, "").
std::pair<std::string_view, std::string_view> splitAtNul(const uint8_t* data, size_t size);

}  // namespace cairn::fuzz
