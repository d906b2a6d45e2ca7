# The tracked outdoor robot: PWM-driven tracks with turn-dependent slip, and GPS.
extends: ../sim.yaml
robot: {model: tracked, wheel_radius_m: 0.1, track_width_m: 0.5, max_speed_mps: 0.4, max_yaw_rate_radps: 0.8}
gps: {enabled: true}
route: {speed_mps: 0.35}
