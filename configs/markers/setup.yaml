# The robot's camera on the RobotAtFactory 4.0 field (field.yaml): 640x480, about 65
# degrees across, mild barrel distortion, 0.2 m above the floor, tilted 0.5 rad down
# so that it sees the floor from 0.15 m ahead and the wall markers (10 cm up) beyond 0.4 m.
setup:
  field_file: field.yaml
  camera:
    width_px: 640
    height_px: 480
    fx_px: 500.0
    fy_px: 500.0
    cx_px: 319.5
    cy_px: 239.5
    distortion: [-0.12, 0.05, 0.001, -0.0005, 0.0]
    mount_x_m: 0.05
    mount_y_m: 0.0
    mount_z_m: 0.20
    mount_pitch_down_rad: 0.50
    mount_yaw_rad: 0.0
  render:
    background_grey: 140
    quiet_zone_fraction: 0.25
    near_clip_m: 0.02
