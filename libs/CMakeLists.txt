# Pure C++ libraries, one folder each; only bus/ includes LCM.
cairn_add_subdirectories()
