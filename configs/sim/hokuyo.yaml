# The Mines rig's sensor: a Hokuyo URG-04LX (240 degrees, 682 beams, 4 m).
extends: ../sim.yaml
lidar: {model: hokuyo_urg}
