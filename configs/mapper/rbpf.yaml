# cairn-mapper with the Rao-Blackwellised particle filter (libs/particle_slam), GMapping's
# defaults (slam_gmapping's parameters; names in the comments) except where noted. Maps any log
# cairn-import wrote as it is (the lidar mount from its TF_STATIC):
#   cairn-mapper --config configs/mapper/rbpf.yaml --offline IN.lcmlog -o OUT.lcmlog
algorithm: rbpf
rbpf:
  filter:
    num_particles: 30            # particles
    resample_threshold: 0.5      # resampleThreshold: resample when N_eff < 0.5 N
    minimum_score: 0.0           # minimumScore (same units: sum over beams of a per-beam score in [0, 1])
    likelihood_gain: 3.0         # ogain
    resolution_m: 0.05           # delta
    max_usable_range_m: 30.0     # maxUrange
    seed: 1
    motion_model:
      model: differential        # or tracked (skid-steer slip as in configs/sim tracked presets)
      translation_per_translation: 0.1   # srr
      translation_per_rotation: 0.1      # str
      rotation_per_translation: 0.2      # srt
      rotation_per_rotation: 0.2         # stt
      slip_base: 0.0
      slip_per_yaw_rate: 0.0
    scan_matcher:
      sigma: 0.05                # sigma
      kernel_size: 1             # kernelSize
      likelihood_sigma: 0.075    # lsigma
      null_likelihood: -0.5
      fullness_threshold: 0.1
      linear_step_m: 0.05        # lstep
      angular_step_rad: 0.05     # astep
      refinements: 5             # iterations
      beam_skip: 0               # lskip
    proposal:                    # llsamplerange, llsamplestep, lasamplerange, lasamplestep
      # Not in GMapping: each match also starts from the increment the between-step scans tracked; the better one
      # stands. A fast turn the odometry misses by 0.5 rad otherwise loses the map (Freiburg 079 seed 3: 0.422 -> 0.070 m).
      tracked_start: true
      # Not in GMapping (iterations 0: off): each particle's match refined by Gauss-Newton on point-to-line
      # distances (lines fitted to the cell means) before the Gaussian is fitted around it; hill climbing on
      # the flat score stops ~3 cm off, and the scans go into the maps there. 30 / 0, seeds 1-3, with
      # update.refine_lines: Intel 0.053 -> 0.028, Freiburg 079 0.071 -> 0.042, MIT CSAIL 0.048 -> 0.034 m
      # (mean), +15 % CPU.
      refine_lines:
        iterations: 10
        neighbourhood_cells: 2
        huber_m: 0.02
        max_residual_m: 0.1
        max_shift_m: 0.1
        max_rotation_rad: 0.05
        min_beams: 20
      linear_range_m: 0.01
      linear_step_m: 0.01
      angular_range_rad: 0.005
      angular_step_rad: 0.005
  update:
    linear_update_m: 1.0         # linearUpdate
    angular_update_rad: 0.5      # angularUpdate
    temporal_update_s: -1.0      # temporalUpdate (off)
    match_between_steps: true    # GMapping: false (other scans placed by odometry alone)
    # Not in GMapping (0: off): the between-step match refined with this sharper score sigma (m^2) before it decides
    # the increment and places the scan (Freiburg 079, 30 particles: 0.078 -> 0.071 m); the proposal keeps the flat score.
    refine_sigma: 0.01
    refine_lines:                # not in GMapping (iterations 0: off): then refined by Gauss-Newton on point-to-line distances (lines fitted to the cell means), as filter.proposal.refine_lines
      iterations: 10
      neighbourhood_cells: 2     # line fit over the occupied means in 5 x 5 cells
      huber_m: 0.02
      max_residual_m: 0.1
      max_shift_m: 0.1           # a refinement moving the match farther is not taken
      max_rotation_rad: 0.05
      min_beams: 20
  extra_predictions:             # not in GMapping: odometry increments tried besides the measured one
    # Translation reversed: Freiburg 079's odometry reports backing up as forward motion (30 particles 2.93 -> 0.100 m).
    reversed_odometry: {enabled: true, min_score_gain: 0.02}
    constant_velocity: {enabled: false, min_score_gain: 0.1}   # the previous increment continued (on: MIT CSAIL 1.86 m)
    clearly_off_floor_m: 0.05    # another guess replaces the measured increment only when the match is this far off it (and 3 sigma)
    # As graph SLAM (0: off): a reversal needing more is not tried (MIT CSAIL corridors at 1.3 m/s, Intel scan-stamp
    # bursts; with tracked_start MIT CSAIL seed 3 0.251 -> 0.049 m).
    max_acceleration_mps2: 8.0
process:
  scan_channel: LIDAR_SCAN
  odometry_channel: ODOM_WHEEL
  odometry_type: wheel_odometry_t   # or fusion's odometry_estimate_t (ODOM_ESTIMATE), pose2_stamped_t (POSE_ODOM)
  lidar_mount_xyyaw: []            # from TF_STATIC (base_link -> the scans' frame); [x, y, yaw] overrides it
  tf_static_channel: TF_STATIC
  map_period_s: 5.0
  offline_output_period_s: 60.0    # offline: MAP and TRAJECTORY at most this often in log time (the final ones always)
  map_resolution_m: 0.05
  trajectory_period_s: 2.0
  background_when_offline: false
  odometry_wait_s: 0.5
  deskew: {enabled: false, max_extrapolation_s: 0.05}   # sweeps with beam timing are mapped as recorded
  # The IMU's yaw rate (imu_t on channel, z axis up) as the rotation of each odometry step, the
  # translation staying the odometry's (processes/mapper/imu_yaw_prior.h). gyro_bias_radps and
  # gyro_scale: the gyro's calibration, as fusion's imu section.
  imu_yaw_prior: {enabled: false, channel: IMU, max_gap_s: 0.05, gyro_bias_radps: 0.0, gyro_scale: 1.0}
