# The mapper a config names: graph SLAM (libs/mapping) or the particle filter (libs/particle_slam).
cairn_library(slam SOURCES mapper_factory.cpp DEPS cairn::mapping cairn::particle_slam cairn::core)

cairn_tests(slam SOURCES mapper_factory_test.cpp DEPS cairn::slam cairn_mapping_testing)
