# The chosen MLP shape (2 x 14, from the search in bench.yaml) without searching again;
# the held-out loop is driven at the grid's four headings, so that only the image
# effects are new to the models.
extends: bench.yaml
held_out_headings: grid
search: false
mlp: {hidden_layers: 2, neurons: 14}
