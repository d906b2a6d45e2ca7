# cairn-cmd-mux: which velocity source drives the base (CMD_VEL). The fresh input of
# highest priority holds the output; one silent for its timeout releases it (to the next
# fresh input, or to nobody with one stop). Every key is required.
output_channel: CMD_VEL
update_rate_hz: 50.0
inputs:
  # The dashboard's teleop (configs/dashboard/teleop.yaml). The page repeats a held key every
  # 50 ms and sends a stop on release; the stop holds the robot until teleop is silent for
  # timeout_s, then the planner has it back.
  - {name: teleop, channel: CMD_VEL_TELEOP, priority: 100, timeout_s: 0.5}
  # cairn-planner publishes at control_rate_hz (20 Hz) while it pursues a goal.
  - {name: nav, channel: CMD_VEL_NAV, priority: 10, timeout_s: 0.5}
