// TUM trajectories (libs/io/tum).

#include "fuzz_files.h"
#include "io/tum.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = cairn::fuzz::writeFile("input.tum", data, size);
  (void)cairn::io::readTum(path);
  return 0;
}
