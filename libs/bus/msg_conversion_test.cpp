#include "bus/msg_conversion.h"

#include "testing/catch.h"

namespace cairn::bus {

TEST_CASE("poses survive conversion to messages and back") {
  const Pose2 T_map_base(1.5, -2.0, 0.3);
  CHECK(fromMsg(toMsg(T_map_base)).isApprox(T_map_base));
  const auto stamped = toStampedMsg(42, "map", "base_link", T_map_base);
  CHECK(stamped.utime == 42);
  CHECK(stamped.frame_id == "map");
  CHECK(stamped.child_frame_id == "base_link");
  CHECK(fromMsg(stamped).isApprox(T_map_base));
}

}  // namespace cairn::bus
