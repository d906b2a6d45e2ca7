cairn_library(particle_slam
  SOURCES cow_grid.cpp scan_matcher.cpp resampling.cpp particle_filter.cpp rbpf_mapper.cpp
  DEPS cairn::mapping cairn::core Eigen3::Eigen)

cairn_tests(particle_slam
  SOURCES cow_grid_test.cpp scan_matcher_test.cpp resampling_test.cpp particle_filter_test.cpp rbpf_mapper_test.cpp
  DEPS cairn::particle_slam cairn_mapping_testing)
