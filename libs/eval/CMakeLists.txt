# Accuracy metrics: Kuemmerle relations, absolute trajectory error. No LCM, no files
# beyond what libs/io reads.
cairn_library(eval
  SOURCES error_stats.cpp trajectory_lookup.cpp relations_metric.cpp ate.cpp
  DEPS cairn::io cairn::core)
