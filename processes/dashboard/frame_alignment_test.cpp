#include "frame_alignment.h"

#include "testing/catch.h"

namespace cairn::dashboard {

TEST_CASE("ground truth in the world frame is aligned to the map by the first poses") {
  FrameAlignment alignment;
  // The simulator starts the robot at (7, 3) facing +y in the world; SLAM starts at the origin.
  const Pose2 T_world_map(7.0, 3.0, M_PI / 2);
  for (int i = 0; i < 10; ++i) {
    const Pose2 T_map_base(0.1 * i, 0.0, 0.0);
    alignment.add("GROUND_TRUTH", "world", 20'000 * i, T_world_map * T_map_base);
  }
  CHECK(alignment.fixedFrame() == "world");  // no map pose yet
  // The mapper begins later; its first pose is matched with the truth at that time.
  CHECK(alignment.add("POSE_MAP", "map", 100'000, Pose2(0.5, 0.0, 0.0)));
  CHECK(alignment.fixedFrame() == "map");
  const Alignment& a = alignment.alignments().at("world");
  CHECK(a.channel == "GROUND_TRUTH");
  CHECK(a.reference_channel == "POSE_MAP");
  CHECK(a.T_fixed_frame.isApprox(T_world_map.inverse(), 1e-9));
  // Later SLAM drift does not move the alignment.
  CHECK_FALSE(alignment.add("POSE_MAP", "map", 200'000, Pose2(5.0, 1.0, 0.3)));
  CHECK(alignment.alignments().at("world").T_fixed_frame.isApprox(T_world_map.inverse(), 1e-9));
}

TEST_CASE("a frame whose poses never meet the fixed frame's in time stays unaligned") {
  FrameAlignment alignment(4);
  alignment.add("POSE_MAP", "map", 0, Pose2());
  alignment.add("POSE_ODOM", "odom", 10'000'000, Pose2(1, 0, 0));
  CHECK(alignment.fixedFrame() == "map");
  CHECK(alignment.alignments().empty());
}

}  // namespace cairn::dashboard
