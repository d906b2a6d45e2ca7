#include "mapping/mapper_interface.h"

#include <stdexcept>

#include "mapping/map_state.h"

namespace cairn::mapping {

const char* toString(ScanStatus status) {
  switch (status) {
    case ScanStatus::kInserted: return "inserted";
    case ScanStatus::kMotionFiltered: return "motion_filtered";
    case ScanStatus::kNoValidPoints: return "no_valid_points";
    case ScanStatus::kOutOfOrder: return "out_of_order";
  }
  return "unknown";
}

MapState Mapper::captureState() { throw std::logic_error("this mapper keeps no state to save"); }

}  // namespace cairn::mapping
