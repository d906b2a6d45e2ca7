extends: husky.yaml
fusion: {filter: {type: aukf}}
