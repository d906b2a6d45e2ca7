# Localization on a frozen map, without any bus: AMCL (likelihood field or beam model,
# KLD, augmented-MCL recovery) and scan-to-map matching with the mapping library's matchers.
cairn_library(localization
  SOURCES localization_map.cpp distance_field.cpp scan_beams.cpp likelihood_field_model.cpp beam_model.cpp
          sensor_model.cpp particle_set.cpp localizer.cpp amcl.cpp map_grid.cpp scan_to_map.cpp
          localizer_factory.cpp
  DEPS cairn::core cairn::io cairn::mapping)

# Test-only helpers: a small asymmetric room and a lidar simulated by ray casting in it.
add_library(cairn_localization_testing STATIC testing_map.cpp)
target_link_libraries(cairn_localization_testing PUBLIC cairn::localization)

cairn_tests(localization
  SOURCES localization_map_test.cpp distance_field_test.cpp sensor_model_test.cpp
          particle_set_test.cpp amcl_test.cpp scan_to_map_test.cpp
  DEPS cairn::localization cairn_localization_testing cairn_mapping_testing)
