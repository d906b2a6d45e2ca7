# The Intel lab robot's odometry poses (the log has no ticks): the calibrator splits each
# increment into wheel travel with this track width, so radii are relative scales and the
# track width scales the turn rate. Radius values are nominal.
wheel_radius_left_m: 0.1
wheel_radius_right_m: 0.1
track_width_m: 0.4
ticks_per_revolution: 1000
