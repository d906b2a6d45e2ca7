# cairn-demo: a robot circling inside a round room.
rate_hz: 10.0
room_radius_m: 5.0
drive_radius_m: 2.0
speed_mps: 0.5
num_beams: 360
