# cairn-feature-extractor de-skewing only: no occlusion or grazing-beam filter.
extends: ../../configs/feature_extractor.yaml
preprocessing: {occlusion: {enabled: false}, parallel: {enabled: false}}
