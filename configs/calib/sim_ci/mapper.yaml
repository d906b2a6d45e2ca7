extends: ../sim/mapper.yaml
