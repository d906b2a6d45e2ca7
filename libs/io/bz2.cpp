#include "io/bz2.h"

#include <algorithm>

#include <bzlib.h>

namespace cairn::io {
namespace {

// The output grows as it fills, so that a damaged size field cannot make us allocate
// gigabytes up front.
constexpr size_t kInitialOutput = size_t{1} << 20;

}  // namespace

std::string decompressBz2(const uint8_t* data, size_t size, size_t expected_size, std::vector<uint8_t>* out) {
  out->assign(std::min(expected_size, std::max(kInitialOutput, 8 * size)), 0);
  bz_stream stream{};
  if (BZ2_bzDecompressInit(&stream, 0, 0) != BZ_OK) return "cannot initialise bz2";
  stream.next_in = const_cast<char*>(reinterpret_cast<const char*>(data));
  stream.avail_in = static_cast<unsigned>(size);
  size_t produced = 0;
  int status = BZ_OK;
  while (status == BZ_OK) {
    if (produced == out->size() && out->size() < expected_size) out->resize(std::min(expected_size, 2 * out->size()));
    stream.next_out = reinterpret_cast<char*>(out->data() + produced);
    stream.avail_out = static_cast<unsigned>(out->size() - produced);
    const unsigned in_before = stream.avail_in;
    const unsigned out_before = stream.avail_out;
    status = BZ2_bzDecompress(&stream);
    produced = out->size() - stream.avail_out;
    const bool progressed = stream.avail_in != in_before || stream.avail_out != out_before;
    if (status == BZ_OK && !progressed && (produced < out->size() || out->size() == expected_size)) break;
  }
  BZ2_bzDecompressEnd(&stream);
  out->resize(produced);
  if (status == BZ_STREAM_END && produced == expected_size) return "";
  if (status == BZ_STREAM_END) {
    return "bz2 stream ends after " + std::to_string(produced) + " of " + std::to_string(expected_size) + " bytes";
  }
  if (status == BZ_OK && produced < expected_size) return "bz2 stream cut off after " + std::to_string(produced) + " bytes";
  if (status == BZ_OK) return "bz2 stream longer than the stated " + std::to_string(expected_size) + " bytes";
  return "bad bz2 data (error " + std::to_string(status) + ") after " + std::to_string(produced) + " bytes";
}

}  // namespace cairn::io
