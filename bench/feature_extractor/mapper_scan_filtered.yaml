# cairn-mapper on cairn-sim, fed the de-skewed SCAN_FILTERED of cairn-feature-extractor.
extends: ../../configs/mapper/sim.yaml
process: {scan_channel: SCAN_FILTERED}
