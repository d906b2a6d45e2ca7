# The soak's world (cairn-device-emulator's simulator, configs/drivers/emulator_sim.yaml) driving
# its route over and over: bench/mapper_memory/run.py writes --duration seconds of it (30 min by
# default, about 8 laps of the 114 m route at 0.5 m/s), deterministic (seed 1).
extends: ../../configs/drivers/emulator_sim.yaml
route: {laps: 1000}
