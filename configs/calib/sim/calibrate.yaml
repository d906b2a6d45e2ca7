extends: ../calibrate.yaml
