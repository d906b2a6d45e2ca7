// CARMEN logs (libs/io/carmen_reader, carmen_parse), plain or gzip: every record.

#include "fuzz_files.h"
#include "io/carmen_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = cairn::fuzz::writeFile("input.clf", data, size);
  cairn::io::CarmenReader reader(path);
  while (reader.next()) {
  }
  return 0;
}
