# The default world and route outdoors-like: the sun in the lidar's view now and then
# (bursts of spurious short returns in a 20-degree sector, a few seconds each). The feature
# extractor's isolated-beam filter removes them (configs/feature_extractor.yaml).
extends: ../sim.yaml
lidar:
  sunlight_bursts: {bursts_per_minute: 6.0, duration_s: 3.0, width_deg: 20.0, beam_probability: 0.5}
