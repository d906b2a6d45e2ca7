extends: ../mines/mapper.yaml
