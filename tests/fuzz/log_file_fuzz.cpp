// LCM log files (libs/bus/log_file): every event the reader can step to.

#include "bus/log_file.h"
#include "fuzz_files.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = cairn::fuzz::writeFile("input.lcmlog", data, size);
  cairn::bus::LogReader reader(path);
  while (reader.next()) {
  }
  return 0;
}
