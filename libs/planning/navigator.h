#pragma once

// The planner's core without any bus: map, goal, pose and scan in; path, velocity
// command and status out. Replans on a new goal or map, periodically, on deviation,
// on a blocked path and when the local controller is stuck; stops when the pose or
// scan goes stale, when no path exists, and on every rejected input. When no plan can
// start because an obstacle is within the robot's radius, it backs slowly away from
// the nearest scan point until a retry plans again.

#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "planning/navigator_options.h"
#include "planning/path_tracker.h"

namespace cairn::planning {

struct NavigatorStatus {
  std::string state = "idle";  // idle, following, reached, rejected, no_path, failed, stale_input, no_map
  std::string reason;          // why the state was entered, in words
  std::string plan_status = "none";  // toString(PlanStatus) of the last plan or goal check
  std::string planner;
  double plan_time_s = 0.0;
  double path_length_m = 0.0;
  double distance_to_goal_m = 0.0;
  double deviation_m = 0.0;
  int replans = 0;
  int goals_accepted = 0;
  int goals_rejected = 0;
  int maps_rejected = 0;
  bool active = false;   // a goal is being pursued
  bool stopped = true;   // the last command was zero
};

class Navigator {
 public:
  explicit Navigator(const NavigatorOptions& options);
  ~Navigator();

  // False (and the old map kept) for an inconsistent grid. An empty grid clears the map.
  bool setMap(const OccupancyGrid& grid);
  // False when the goal is not finite, outside the map, in an obstacle or there is no map.
  // With a heading, the robot turns in place to it once within tolerance of the position.
  bool setGoal(const Eigen::Vector2d& goal_map, double tolerance_m, std::optional<double> yaw_rad = std::nullopt);
  void setPose(const Pose2& T_map_base, double t_s);
  void setScan(std::vector<Eigen::Vector2d> points_base, double t_s);
  void setSonar(std::vector<SonarEcho> echoes, double t_s) { sonar_.setEchoes(std::move(echoes), t_s); }

  // One control tick at time t_s: the command to send.
  Twist step(double t_s);

  const NavigatorStatus& status() const { return status_; }
  const Path2& path() const { return path_; }
  // True once after each new global path.
  bool takePathChanged() { return std::exchange(path_changed_, false); }
  const Costmap& staticCostmap() const { return static_costmap_; }

 private:
  struct Goal {
    Eigen::Vector2d p_map;
    double tolerance_m;
    std::optional<double> yaw_rad;
  };
  // At the goal's position: the command that turns to its heading, or nullopt once there.
  std::optional<Twist> turnToGoalHeading(double dt);
  Twist stop(const std::string& state, const std::string& reason);
  void dropGoal(const std::string& state, const std::string& reason);
  std::optional<std::string> staleInput(double t_s) const;
  std::optional<std::string> replanReason(double t_s, const Costmap& local);
  // False when no path came out; the robot then stops.
  bool replan(const Costmap& local, double t_s, const std::string& reason);
  // While no plan can start because the robot is inside an obstacle's inscribed
  // radius: creep away from the nearest scan point, never towards another one.
  Twist backOff() const;

  NavigatorOptions options_;
  std::unique_ptr<GlobalPlanner> global_;
  std::unique_ptr<LocalController> local_;
  VelocityLimiter limiter_;
  SonarGuard sonar_;
  OccupancyGrid grid_;
  Costmap static_costmap_;
  std::optional<Goal> goal_;
  std::optional<Pose2> T_map_base_;
  double pose_t_s_ = 0.0, scan_t_s_ = 0.0;
  bool have_scan_ = false;
  std::vector<Eigen::Vector2d> scan_base_;
  Path2 path_;
  PathTracker tracker_;
  std::optional<std::string> pending_replan_;  // a new goal or map
  bool waiting_retry_ = false;
  bool backing_off_ = false;
  bool at_goal_position_ = false;  // the last plan failed: start in collision
  double last_plan_t_s_ = -1e18;
  double last_step_t_s_ = -1.0;
  bool path_changed_ = false;
  NavigatorStatus status_;
};

}  // namespace cairn::planning
