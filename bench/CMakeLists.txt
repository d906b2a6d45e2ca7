# Reproducible benchmarks; each prints a table and writes JSON under build/bench/.
cairn_add_subdirectories()
