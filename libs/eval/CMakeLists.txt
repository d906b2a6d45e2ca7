# Accuracy metrics: Kuemmerle relations, absolute trajectory error. No LCM, no files
# beyond what libs/io reads.
cairn_library(eval
  SOURCES error_stats.cpp trajectory_lookup.cpp relations_metric.cpp ate.cpp
  DEPS cairn::io cairn::core)
cairn_tests(eval
  SOURCES trajectory_lookup_test.cpp relations_metric_test.cpp ate_test.cpp
  DEPS cairn::eval)
