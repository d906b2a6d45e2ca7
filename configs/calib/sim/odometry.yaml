# The declared wheel model of cairn-sim's robot (configs/sim.yaml).
wheel_radius_left_m: 0.077
wheel_radius_right_m: 0.077
track_width_m: 0.33
ticks_per_revolution: 2000
