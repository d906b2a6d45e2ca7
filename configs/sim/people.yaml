# The default world and route with people about: one walks the south corridor towards the
# robot and back (beside its path), one crosses the hall's far side, one stands in the hall.
# The walkers must leave no trail in a map; the one standing is an obstacle like any other.
extends: ../sim.yaml
people:
  - {path_xy_m: [[8.0, 4.45], [22.0, 4.45]], speed_mps: 1.0, radius_m: 0.2, start_s: 0.0}
  - {path_xy_m: [[29.5, 27.5], [37.5, 27.5]], speed_mps: 0.8, radius_m: 0.2, start_s: 0.0}
  - {path_xy_m: [[29.5, 23.0], [29.5, 23.0]], speed_mps: 0.0, radius_m: 0.2, start_s: 0.0}
