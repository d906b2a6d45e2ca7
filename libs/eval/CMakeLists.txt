# Accuracy metrics: Kuemmerle relations, absolute trajectory error, map quality (occupied-cell
# precision/recall, wall lines by OpenCV). No LCM, no files beyond what libs/io reads.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
cairn_library(eval
  SOURCES error_stats.cpp trajectory_lookup.cpp relations_metric.cpp ate.cpp
          map_cells.cpp occupancy_match.cpp wall_lines.cpp wall_pairs.cpp map_quality.cpp
  DEPS cairn::io cairn::core ${OpenCV_LIBS})
target_include_directories(cairn_eval SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
cairn_tests(eval
  SOURCES trajectory_lookup_test.cpp relations_metric_test.cpp ate_test.cpp
          occupancy_match_test.cpp wall_lines_test.cpp wall_pairs_test.cpp map_quality_test.cpp
  DEPS cairn::eval)
