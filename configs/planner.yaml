# cairn-planner: costmap, global planner, local controller, replanning and watchdog.
# Every key is required; presets extend this file and name only what they change.
map_file: ""                 # a map_server PGM+YAML; empty: take MAP from the bus
control_rate_hz: 20.0
lidar_mount_xyyaw: [0.1, 0.0, 0.0]   # T_base_laser, as on the robot (configs/sim.yaml)
channels:
  map: MAP
  goal: GOAL
  pose: POSE_MAP
  pose_type: pose2_stamped_t # or wheel_odometry_t (ODOM_WHEEL, map in the odom frame)
  scan: LIDAR_SCAN
  sonar: SONAR               # sonar_ranges_t, the lidar's backup (navigator.sonar)
  path: PATH
  cmd_vel: CMD_VEL
  status: PLANNER_STATUS
navigator:
  default_goal_tolerance_m: 0.15
  path_step_m: 0.05
  goal_yaw_tolerance_rad: 0.1   # goals with a heading: turn in place to within this
  costmap:
    robot_radius_m: 0.2
    inflation_radius_m: 0.6
    cost_scaling_per_m: 5.0
    occupied_threshold: 65
    unknown_policy: lethal   # or free
    scan_obstacle_range_m: 4.0
  global_planner:
    planner: rrt_connect     # or astar
    fallback_to_astar: true
    max_cost: 128            # about 0.34 m from a wall with the costmap above
    endpoint_relief_m: 0.5
    timeout_s: 0.1
    cost_weight: 3.0
    astar_heuristic_weight: 1.0  # > 1: weighted A* (bounded suboptimal, faster)
    rrt_range_m: 2.0
    seed: 1
  local_planner:
    controller: potential_field  # or pure_pursuit
    limits:
      max_speed_mps: 0.5
      max_yaw_rate_radps: 1.5
      max_accel_mps2: 0.8
      max_yaw_accel_radps2: 3.0
    potential_field:
      lookahead_m: 0.6
      attraction_gain: 1.0
      repulsion_gain: 0.05
      influence_distance_m: 0.6
      heading_gain: 2.5
      rotate_in_place_rad: 1.0
      approach_distance_m: 0.5
      virtual_obstacle_radius_m: 0.5
      stuck:
        window_s: 4.0
        min_progress_m: 0.15
        escape: virtual_obstacle   # or random_walk, replan
        escape_duration_s: 2.0
        escalate_after: 2          # then hand back to the global planner (0: never)
        seed: 1
    pure_pursuit:
      lookahead_time_s: 1.5
      min_lookahead_m: 0.25
      max_lookahead_m: 0.9
      min_turn_radius_m: 0.6
      obstacle_slowdown_m: 0.5
      approach_distance_m: 0.5
      min_approach_speed_mps: 0.05
      rotate_in_place_rad: 0.8
      rotate_gain: 2.0
  replan:
    period_s: 5.0
    deviation_m: 0.4
    blocked_horizon_m: 2.0
    retry_period_s: 1.0
  watchdog:
    pose_timeout_s: 0.5
    scan_timeout_s: 0.5
    require_scan: true
  sonar:                       # echoes the lidar does not see (glass, low obstacles)
    enabled: true
    stop_distance_m: 0.25        # from the robot's edge
    slow_distance_m: 1.0
    lidar_margin_m: 0.2          # a scan point this far beyond an echo explains it
    corridor_margin_m: 0.1       # beside the robot's width plus this: not in the way
    timeout_s: 0.5
