#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cairn::io {

// Decompresses a bz2 stream into `out`, expecting `expected_size` bytes. On damage or a
// cut-off stream `out` keeps what decoded before the damage and the result names it;
// an empty result means success.
std::string decompressBz2(const uint8_t* data, size_t size, size_t expected_size, std::vector<uint8_t>* out);

}  // namespace cairn::io
