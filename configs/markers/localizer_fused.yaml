# The per-marker poses fused by weight with outlier rejection (the analytical baseline).
extends: localizer.yaml
analytical: {method: fused}
