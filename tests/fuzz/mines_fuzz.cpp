// Mines ParisTech .dat logs (libs/io/mines_reader): every scan line.

#include "fuzz_files.h"
#include "io/mines_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = cairn::fuzz::writeFile("input.dat", data, size);
  cairn::io::MinesReader reader(path);
  while (reader.next()) {
  }
  return 0;
}
