extends: husky.yaml
fusion: {filter: {type: ukf}}
