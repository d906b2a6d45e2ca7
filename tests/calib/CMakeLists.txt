find_package(nlohmann_json REQUIRED)
cairn_integration_test(calib_presets_test SOURCES calib_presets_test.cpp
  DEPS nlohmann_json::nlohmann_json NEEDS cairn-sim cairn-calibrate cairn-mapper)
