# The Mines rig as BreezySLAM declares it (examples/mines.py): wheel radius 77 mm, half
# axle 165 mm, 2000 ticks per wheel revolution.
wheel_radius_left_m: 0.077
wheel_radius_right_m: 0.077
track_width_m: 0.33
ticks_per_revolution: 2000
