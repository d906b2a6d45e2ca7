// Kuemmerle benchmark relations (libs/io/relations_reader).

#include "fuzz_files.h"
#include "io/relations_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = cairn::fuzz::writeFile("input.relations", data, size);
  (void)cairn::io::readRelations(path);
  return 0;
}
