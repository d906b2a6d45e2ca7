#include "planning/navigator.h"

#include <cmath>
#include <utility>

#include "core/angles.h"
#include "core/options_check.h"
#include "planning/path_smoothing.h"

namespace cairn::planning {
namespace {

// Statuses that no retry can fix: the goal is dropped.
bool isFinal(PlanStatus status) {
  return status == PlanStatus::kGoalOutsideMap || status == PlanStatus::kInvalidInput || status == PlanStatus::kNoMap;
}

}  // namespace

Navigator::Navigator(const NavigatorOptions& options)
    : options_(options::checked(options, "navigator options")),
      global_(makeGlobalPlanner(options.global_planner)),
      local_(makeLocalController(options.local_planner)),
      limiter_(options.local_planner.limits),
      sonar_(options.sonar, options.costmap.robot_radius_m) {}

Navigator::~Navigator() = default;

bool Navigator::setMap(const OccupancyGrid& grid) {
  std::string error;
  if (!grid.isValid(&error)) {
    ++status_.maps_rejected;
    status_.reason = "map rejected: " + error;
    return false;
  }
  if (grid == grid_) return true;  // a mapper republishing the same map changes nothing
  grid_ = grid;
  static_costmap_ = Costmap(grid, options_.costmap);
  if (!goal_) return true;
  const PlanStatus check = checkEndpoints(static_costmap_, goal_->p_map, goal_->p_map);
  if (check == PlanStatus::kNoMap || check == PlanStatus::kGoalOutsideMap) {
    status_.plan_status = toString(check);
    dropGoal(check == PlanStatus::kNoMap ? "no_map" : "failed", std::string("map changed: ") + toString(check));
  } else {
    // The path was planned on the old map: stop following it until replanned.
    path_.clear();
    tracker_ = PathTracker();
    pending_replan_ = "map changed";
  }
  return true;
}

bool Navigator::setGoal(const Eigen::Vector2d& goal_map, double tolerance_m, std::optional<double> yaw_rad) {
  PlanStatus check = checkEndpoints(static_costmap_, goal_map, goal_map);
  if (check == PlanStatus::kStartInCollision) check = PlanStatus::kGoalInCollision;  // start == goal here
  // 0 asks for the default tolerance; a negative one is a caller's mistake.
  if (check == PlanStatus::kSolved && !(std::isfinite(tolerance_m) && tolerance_m >= 0.0)) check = PlanStatus::kInvalidInput;
  if (check == PlanStatus::kSolved && yaw_rad && !std::isfinite(*yaw_rad)) check = PlanStatus::kInvalidInput;
  status_.plan_status = toString(check);
  if (check != PlanStatus::kSolved) {
    ++status_.goals_rejected;
    dropGoal("rejected", std::string("goal rejected: ") + toString(check));
    return false;
  }
  ++status_.goals_accepted;
  goal_ = Goal{goal_map, tolerance_m > 0.0 ? tolerance_m : options_.default_goal_tolerance_m, yaw_rad};
  at_goal_position_ = false;
  path_.clear();
  tracker_ = PathTracker();
  pending_replan_ = "new goal";
  status_.active = true;
  status_.state = "following";
  status_.reason = "new goal";
  return true;
}

void Navigator::setPose(const Pose2& T_map_base, double t_s) {
  T_map_base_ = T_map_base;
  pose_t_s_ = t_s;
}

void Navigator::setScan(std::vector<Eigen::Vector2d> points_base, double t_s) {
  scan_base_ = std::move(points_base);
  scan_t_s_ = t_s;
  have_scan_ = true;
}

void Navigator::dropGoal(const std::string& state, const std::string& reason) {
  goal_.reset();
  path_.clear();
  tracker_ = PathTracker();
  pending_replan_.reset();
  local_->reset();
  status_.active = false;
  stop(state, reason);
}

Twist Navigator::stop(const std::string& state, const std::string& reason) {
  status_.state = state;
  status_.reason = reason;
  status_.stopped = true;
  limiter_.reset();  // a stop is immediate; the next start ramps up from rest
  return Twist{};
}

std::optional<std::string> Navigator::staleInput(double t_s) const {
  if (!T_map_base_) return "no pose yet";
  if (t_s - pose_t_s_ > options_.watchdog.pose_timeout_s) return "pose stale";
  if (options_.watchdog.require_scan && !have_scan_) return "no scan yet";
  if (options_.watchdog.require_scan && t_s - scan_t_s_ > options_.watchdog.scan_timeout_s) return "scan stale";
  return std::nullopt;
}

std::optional<std::string> Navigator::replanReason(double t_s, const Costmap& local) {
  const double since = t_s - last_plan_t_s_;
  if (pending_replan_) return std::exchange(pending_replan_, std::nullopt);
  if (waiting_retry_) {
    if (since < options_.replan.retry_period_s) return std::nullopt;
    return "retry";
  }
  if (tracker_.empty()) return "no path";
  if (options_.replan.period_s > 0.0 && since >= options_.replan.period_s) return "periodic";
  if (tracker_.deviation() > options_.replan.deviation_m) return "deviation";
  if (tracker_.blocked(local, options_.replan.blocked_horizon_m)) return "path blocked";
  if (local_->takeReplanRequest()) return "stuck";
  return std::nullopt;
}

bool Navigator::replan(const Costmap& local, double t_s, const std::string& reason) {
  last_plan_t_s_ = t_s;
  ++status_.replans;
  const PlanResult result = global_->plan(local, T_map_base_->translation(), goal_->p_map);
  status_.plan_status = toString(result.status);
  status_.planner = result.planner;
  status_.plan_time_s = result.planning_time_s;
  backing_off_ = result.status == PlanStatus::kStartInCollision;
  if (!result.solved()) {
    const std::string why = reason + ": " + toString(result.status);
    path_.clear();
    tracker_ = PathTracker();
    if (isFinal(result.status)) {
      dropGoal("failed", why);
    } else {
      waiting_retry_ = true;
      stop("no_path", why);
    }
    return false;
  }
  waiting_retry_ = false;
  path_ = result.path;
  tracker_ = PathTracker(path_, options_.path_step_m);
  tracker_.update(T_map_base_->translation());
  local_->reset();
  path_changed_ = true;
  status_.path_length_m = pathLength(path_);
  status_.state = "following";
  status_.reason = reason;
  return true;
}

Twist Navigator::backOff() const {
  constexpr double kSpeedMps = 0.1;
  const Eigen::Vector2d* nearest = nullptr;
  for (const Eigen::Vector2d& q : scan_base_) {
    if (!nearest || q.squaredNorm() < nearest->squaredNorm()) nearest = &q;
  }
  if (!nearest || nearest->norm() > options_.costmap.inflation_radius_m) return Twist{};
  Twist cmd{nearest->x() > 0.0 ? -kSpeedMps : kSpeedMps, 0.0};
  // Nothing within the robot's radius in the half-plane it moves into, except the
  // obstacle it leaves (which lies in the other half-plane).
  for (const Eigen::Vector2d& q : scan_base_) {
    if (q.x() * cmd.vx_mps > 0.0 && q.norm() < options_.costmap.robot_radius_m + 0.05) return Twist{};
  }
  return cmd;
}

Twist Navigator::step(double t_s) {
  const double dt = last_step_t_s_ < 0.0 ? 0.0 : std::max(0.0, t_s - last_step_t_s_);
  last_step_t_s_ = t_s;
  if (!goal_) return stop(status_.state, status_.reason);
  if (static_costmap_.empty()) {
    dropGoal("no_map", "no map");
    return Twist{};
  }
  if (const auto stale = staleInput(t_s)) return stop("stale_input", *stale);
  const Eigen::Vector2d p = T_map_base_->translation();
  status_.distance_to_goal_m = (goal_->p_map - p).norm();
  // Once within tolerance the position counts as reached, also while turning to the
  // heading (turning in place can shift the pose estimate by a few centimetres).
  if (status_.distance_to_goal_m <= goal_->tolerance_m) at_goal_position_ = true;
  if (at_goal_position_) {
    if (const auto turn = turnToGoalHeading(dt)) return *turn;
    dropGoal("reached", goal_->yaw_rad ? "at the goal and its heading" : "within tolerance of the goal");
    return Twist{};
  }
  Costmap local = static_costmap_;
  std::vector<Eigen::Vector2d> obstacles_map;
  for (const Eigen::Vector2d& q : scan_base_) {
    if (q.norm() <= options_.costmap.scan_obstacle_range_m) obstacles_map.push_back(*T_map_base_ * q);
  }
  const std::vector<Eigen::Vector2d> unseen = sonar_.unseen(scan_base_, t_s);
  for (const Eigen::Vector2d& q : unseen) obstacles_map.push_back(*T_map_base_ * q);
  local.addObstacles(obstacles_map);
  tracker_.update(p);
  if (const auto reason = replanReason(t_s, local)) {
    if (!replan(local, t_s, *reason)) return Twist{};
  }
  if (tracker_.empty() && backing_off_ && waiting_retry_) {
    const Twist cmd = limiter_.limit(backOff(), dt);
    status_.stopped = cmd.vx_mps == 0.0;
    return cmd;
  }
  if (tracker_.empty()) return stop(status_.state, status_.reason);
  status_.deviation_m = tracker_.deviation();
  ControlInput input{t_s, *T_map_base_, &tracker_, scan_base_};
  input.obstacles_base.insert(input.obstacles_base.end(), unseen.begin(), unseen.end());
  std::string sonar_reason;
  const Twist wanted = sonar_.limit(local_->compute(input), unseen, &sonar_reason);
  if (!sonar_reason.empty()) status_.reason = sonar_reason;
  else if (status_.reason.rfind("sonar:", 0) == 0) status_.reason = "sonar clear again";
  const Twist cmd = limiter_.limit(wanted, dt);
  status_.stopped = cmd.vx_mps == 0.0 && cmd.yaw_rate_radps == 0.0;
  return cmd;
}

std::optional<Twist> Navigator::turnToGoalHeading(double dt) {
  if (!goal_->yaw_rad) return std::nullopt;
  const double error = wrapAngle(*goal_->yaw_rad - T_map_base_->yaw());
  if (std::abs(error) <= options_.goal_yaw_tolerance_rad) return std::nullopt;
  status_.state = "following";
  status_.reason = "turning to the goal heading";
  // Proportional, at least a slow turn so that the last degrees do not take forever.
  const double max_rate = options_.local_planner.limits.max_yaw_rate_radps;
  const double rate = std::copysign(std::clamp(2.0 * std::abs(error), 0.2, max_rate), error);
  const Twist cmd = limiter_.limit(Twist{0.0, rate}, dt);
  status_.stopped = cmd.yaw_rate_radps == 0.0;
  return cmd;
}

}  // namespace cairn::planning
