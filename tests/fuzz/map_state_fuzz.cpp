// The mapper's saved state (libs/mapping/map_state_decode.cpp, msgpack): decoded and checked.

#include "fuzz_files.h"
#include "mapping/map_state.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    (void)cairn::mapping::decodeMapState(std::string(reinterpret_cast<const char*>(data), size), "input.state");
  } catch (const cairn::mapping::MapStateError&) {
    // A corrupt state is refused with the reason.
  }
  return 0;
}
