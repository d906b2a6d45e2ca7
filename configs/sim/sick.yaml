# A SICK LMS (180 degrees at 0.5 degrees, 75 Hz, 80 m), as in the Kuemmerle logs.
extends: ../sim.yaml
lidar: {model: sick_lms}
