# cairn-feature-extractor with every filter but without motion de-skewing (the baseline).
extends: ../../configs/feature_extractor.yaml
preprocessing: {deskew: {enabled: false}}
