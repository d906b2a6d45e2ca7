# One folder per executable (build/bin/cairn-<name>); each main.cpp stays thin.
cairn_add_subdirectories()
