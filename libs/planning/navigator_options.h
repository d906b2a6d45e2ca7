#pragma once

#include "core/options.h"
#include "planning/costmap.h"
#include "planning/global_planner.h"
#include "planning/local_controller.h"
#include "planning/sonar_guard.h"

namespace cairn::planning {

struct ReplanOptions {
  double period_s = 5.0;            // 0: no periodic replanning
  double deviation_m = 0.4;         // replan when this far off the path
  double blocked_horizon_m = 2.0;   // replan when the next stretch of path is in collision
  double retry_period_s = 1.0;      // after no path or timeout, try again this often
  template <class V> void visit(V& v) {
    v("period_s", period_s, options::Range(0.0, 3600.0));
    v("deviation_m", deviation_m, options::Range(0.01, 100.0));
    v("blocked_horizon_m", blocked_horizon_m, options::Range(0.0, 100.0));
    v("retry_period_s", retry_period_s, options::Range(0.01, 600.0));
  }
};

struct WatchdogOptions {
  double pose_timeout_s = 0.5;
  double scan_timeout_s = 0.5;
  bool require_scan = true;  // false: drive on the static map alone
  template <class V> void visit(V& v) {
    v("pose_timeout_s", pose_timeout_s, options::Range(0.01, 60.0));
    v("scan_timeout_s", scan_timeout_s, options::Range(0.01, 60.0));
    v("require_scan", require_scan);
  }
};

struct NavigatorOptions {
  double default_goal_tolerance_m = 0.15;  // when a goal gives none
  double path_step_m = 0.05;               // densification of the followed path
  double goal_yaw_tolerance_rad = 0.1;     // a goal with a heading: turn in place to within this
  CostmapOptions costmap;
  GlobalPlannerOptions global_planner;
  LocalControllerOptions local_planner;
  ReplanOptions replan;
  WatchdogOptions watchdog;
  SonarGuardOptions sonar;
  template <class V> void visit(V& v) {
    v("default_goal_tolerance_m", default_goal_tolerance_m, options::Range(0.01, 10.0));
    v("path_step_m", path_step_m, options::Range(0.005, 1.0));
    v("goal_yaw_tolerance_rad", goal_yaw_tolerance_rad, options::Range(0.001, 3.15));
    v("costmap", costmap);
    v("global_planner", global_planner);
    v("local_planner", local_planner);
    v("replan", replan);
    v("watchdog", watchdog);
    v("sonar", sonar);
  }
};

}  // namespace cairn::planning
