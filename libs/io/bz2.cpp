#include "io/bz2.h"

#include <bzlib.h>

namespace cairn::io {

std::string decompressBz2(const uint8_t* data, size_t size, size_t expected_size, std::vector<uint8_t>* out) {
  out->assign(expected_size, 0);
  bz_stream stream{};
  if (BZ2_bzDecompressInit(&stream, 0, 0) != BZ_OK) return "cannot initialise bz2";
  stream.next_in = const_cast<char*>(reinterpret_cast<const char*>(data));
  stream.avail_in = static_cast<unsigned>(size);
  stream.next_out = reinterpret_cast<char*>(out->data());
  stream.avail_out = static_cast<unsigned>(expected_size);
  int status = BZ_OK;
  while (status == BZ_OK) {
    const unsigned in_before = stream.avail_in;
    const unsigned out_before = stream.avail_out;
    status = BZ2_bzDecompress(&stream);
    if (status == BZ_OK && stream.avail_in == in_before && stream.avail_out == out_before) break;  // no progress
  }
  const size_t produced = expected_size - stream.avail_out;
  BZ2_bzDecompressEnd(&stream);
  out->resize(produced);
  if (status == BZ_STREAM_END && produced == expected_size) return "";
  if (status == BZ_STREAM_END) return "bz2 stream ends after " + std::to_string(produced) + " of " +
                                      std::to_string(expected_size) + " bytes";
  if (status == BZ_OK && stream.avail_out > 0) return "bz2 stream cut off after " + std::to_string(produced) + " bytes";
  if (status == BZ_OK) return "bz2 stream longer than the stated " + std::to_string(expected_size) + " bytes";
  return "bad bz2 data (error " + std::to_string(status) + ") after " + std::to_string(produced) + " bytes";
}

}  // namespace cairn::io
