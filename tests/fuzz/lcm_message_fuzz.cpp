// The bus's decoder path (libs/bus/bus.cpp, input_guard, lcm_walker, lcm_schema): one
// message on a channel with a typed subscription for every cairn type, delivered as
// Bus::deliverToAll delivers it (the guard's schema walk first, then the generated decode
// of the subscriptions' types), and the conversions the processes apply to what decodes.

#include "bus/grid_conversion.h"
#include "bus/memory_bus.h"
#include "bus/msg_conversion.h"
#include "fuzz_files.h"
#include "fuzz_lcm_types.h"  // generated: CAIRN_FUZZ_FOR_EACH_LCM_TYPE over lcmtypes/*.lcm

namespace {

template <class Msg> void use(const Msg&) {}
void use(const cairn::laser_scan_t& msg) {
  cairn::LaserScan scan;
  (void)cairn::bus::fromMsg(msg, &scan);
}
void use(const cairn::occupancy_grid_t& msg) {
  std::vector<int8_t> cells;
  std::string error;
  (void)cairn::bus::gridCells(msg, &cells, &error);
}
void use(const cairn::pose2_stamped_t& msg) { (void)cairn::bus::fromMsg(msg); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > (1u << 24)) return 0;
  // A fresh bus per input: the guard's per-channel stamp state starts empty, so every
  // input replays alone exactly as it ran.
  cairn::bus::MemoryBus bus;
#define CAIRN_FUZZ_SUBSCRIBE(type) bus.subscribe<cairn::type>("FUZZ", [](const cairn::type& msg) { use(msg); });
  CAIRN_FUZZ_FOR_EACH_LCM_TYPE(CAIRN_FUZZ_SUBSCRIBE)
#undef CAIRN_FUZZ_SUBSCRIBE
  bus.inject("FUZZ", 0, data, static_cast<int>(size));
  bus.handleAll();
  return 0;
}
