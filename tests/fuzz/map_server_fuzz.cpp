// map_server maps (libs/io/map_server): the YAML before the input's first NUL byte, the
// PGM image after it, written beside the YAML as map.pgm (the name the seeds' YAML uses).

#include "fuzz_files.h"
#include "io/map_server.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto [yaml, image] = cairn::fuzz::splitAtNul(data, size);
  cairn::fuzz::writeFile("map.pgm", image);
  const std::string path = cairn::fuzz::writeFile("map.yaml", yaml);
  try {
    (void)cairn::io::readMapServer(path);
  } catch (const std::runtime_error&) {
    // A bad map is refused with the file and the reason.
  }
  return 0;
}
