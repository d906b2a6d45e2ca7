# cairn-mapper, graph SLAM (libs/mapping). Defaults follow Cartographer's published 2D
# configuration (trajectory_builder_2d.lua, pose_graph.lua); every key is required.
algorithm: graph_slam                  # or rbpf, the particle filter (configs/mapper/rbpf.yaml)
local_slam:
  min_range_m: 0.0
  max_range_m: 30.0
  missing_data_ray_length_m: 5.0       # beams without return clear this far
  voxel_filter_size_m: 0.025
  adaptive_voxel_filter:               # points for local scan matching
    max_length_m: 0.5
    min_num_points: 200
    max_range_m: 50.0
  loop_closure_adaptive_voxel_filter:  # points kept per node for loop closure
    max_length_m: 0.9
    min_num_points: 100
    max_range_m: 50.0
  use_online_correlative_scan_matching: true   # Cartographer's default is false
  extra_predictions:                   # searched besides the odometry prediction; one wins by a score gain
    constant_velocity: {enabled: true, min_score_gain: 0.1}    # odometry that stalls, then jumps (MIT CSAIL)
    no_motion: {enabled: false, min_score_gain: 0.1}
    reversed_odometry: {enabled: true, min_score_gain: 0.02}   # odometry that loses its sign backing up (Freiburg 079)
    max_acceleration_mps2: 8.0         # guesses needing more to follow the last scans' velocity are skipped
    min_distinctness: 0.07             # a winning guess must also beat the poses half way back to the prediction and
                                       # as far beyond by this, or the scan cannot resolve the step (a corridor)
  real_time_correlative_scan_matcher:
    linear_search_window_m: 0.1
    angular_search_window_deg: 20.0
    translation_delta_cost_weight: 0.1
    rotation_delta_cost_weight: 0.1
  ceres_scan_matcher:
    occupied_space_weight: 1.0
    translation_weight: 2.0            # Cartographer's 10 keeps the odometry's along-track step (short by 6% on
                                       # MIT CSAIL, mis-stamped on Intel) where the scan sees the motion
    rotation_weight: 20.0              # Cartographer's 40 holds Ceres near the correlative search's angle step
    max_num_iterations: 20
  scan_to_scan_matcher:                # point-to-line ICP of each node's scan against the node before's; the pose
    enabled: true                      # graph adds it beside local SLAM's (pose_graph.scan_to_scan_*; not in Cartographer)
    max_correspondence_distance_m: 0.3 # halves each stage down to the minimum
    min_correspondence_distance_m: 0.08
    iterations_per_stage: 15
    huber_m: 0.02
    max_neighbour_gap_m: 0.15          # beam neighbours farther apart define no line
    translation_prior_weight: 0.02     # toward local SLAM's step, where the lines do not fix it (corridors)
    min_matched_fraction: 0.3          # else local SLAM's relative pose stands
    max_correction_m: 0.1
    max_correction_deg: 2.0
  motion_filter:
    max_time_s: 5.0
    max_distance_m: 0.2
    max_angle_deg: 1.0
  submaps:
    num_range_data: 90
    insert_free_space: true
    grid:
      resolution_m: 0.05
      hit_probability: 0.55
      miss_probability: 0.49
      min_probability: 0.1
      max_probability: 0.9
pose_graph:
  optimize_every_n_nodes: 90
  run_in_background: true          # false: loop closure and optimisation inline (for debugging)
  deterministic_lag_nodes: 90      # with run_in_background false (offline): the back end in its own thread,
                                   # its results shown exactly this many nodes late (0: inline in each node)
  matcher_translation_weight: 500.0     # node-to-submap constraints from local SLAM
  matcher_rotation_weight: 1600.0
  local_slam_pose_translation_weight: 100000.0   # between consecutive nodes
  local_slam_pose_rotation_weight: 100000.0
  scan_to_scan_translation_weight: 0.0      # consecutive nodes' scan-to-scan match (local_slam.scan_to_scan_matcher):
  scan_to_scan_rotation_weight: 50000.0     # its rotation, at half local SLAM's weight (not in Cartographer)
  max_num_final_iterations: 200
  loop_closure_threads: 2          # searches of one node run in parallel; results keep a fixed order
  max_loop_closure_residual_m: 0.5 # loop closures the optimised graph is further than this from are
                                   # dropped and the graph solved again without them (0: keep all)
  constraint_builder:
    sampling_ratio: 0.3
    max_constraint_distance_m: 15.0
    min_score: 0.55
    loop_closure_translation_weight: 11000.0
    loop_closure_rotation_weight: 100000.0
    max_searches_per_node: 2              # of the sampled ones (0: all, as Cartographer): keeps
    max_searches_per_finished_submap: 40  # a log that revisits a place from growing quadratically
    angular_step_range_m: 8.0           # rotations one cell apart at this range (0: at the farthest point, as Cartographer)
    fast_correlative_scan_matcher:
      linear_search_window_m: 7.0
      angular_search_window_deg: 30.0
      branch_and_bound_depth: 7
    ceres_scan_matcher:
      occupied_space_weight: 20.0
      translation_weight: 10.0
      rotation_weight: 1.0
      max_num_iterations: 10
  optimization:
    max_num_iterations: 50
    huber_scale: 10.0               # Huber loss on loop closures
    function_tolerance: 1.0e-6
    num_threads: 1
  # Lifelong mapping (Cartographer's OverlappingSubmapsTrimmer2D): a finished submap whose cells
  # newer finished submaps cover leaves the graph with its nodes and constraints, so memory
  # grows with the area mapped, not with the time spent in it. Off here (benchmark logs pass
  # once); on in the deployment (configs/mapper/sim.yaml). See bench/mapper_memory.
  overlapping_submaps_trimmer:
    enabled: false
    fresh_submaps_count: 1       # per cell, the newest this many finished submaps that know it count
    min_covered_area_m2: 2.0     # a finished submap counted in less than this is trimmed
    min_added_submaps_count: 5   # run after this many more submaps finished
