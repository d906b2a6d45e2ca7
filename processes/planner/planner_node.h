#pragma once

// cairn-planner's wiring: MAP (or a map file), GOAL, the pose and LIDAR_SCAN into the
// Navigator; a control tick that publishes CMD_VEL while a goal is pursued (and one
// stop when it ends), PATH on every new global path, and PLANNER_STATUS on every
// change of state and once a second.

#include <string>

#include "bus/runtime.h"
#include "planner_process_options.h"
#include "planning/navigator.h"

namespace cairn::planner {

class PlannerNode {
 public:
  PlannerNode(bus::Runtime& rt, PlannerProcessOptions options);
  PlannerNode(const PlannerNode&) = delete;
  PlannerNode& operator=(const PlannerNode&) = delete;

  void control();
  void publishStatus();

 private:
  void subscribe();
  void onPose(Utime stamp, const Pose2& T_map_base);
  void publishStatusIfChanged();

  bus::Runtime& rt_;
  PlannerProcessOptions options_;
  planning::Navigator navigator_;
  Pose2 T_base_laser_;
  bool was_active_ = false;
  std::string last_state_, last_reason_;
  int last_decisions_ = 0;
  Utime last_pose_utime_ = 0;  // goals accepted + rejected + maps rejected at the last publish
};

}  // namespace cairn::planner
