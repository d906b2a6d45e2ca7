find_package(nlohmann_json REQUIRED)
cairn_integration_test(calib_presets_test SOURCES calib_presets_test.cpp
  DEPS nlohmann_json::nlohmann_json NEEDS cairn-sim cairn-calibrate cairn-mapper)
# The config patch against the processes that read it (needs the drivers, fusion and
# mapper folders; skipped from the build when one is excluded).
if(TARGET cairn_serial_driver AND TARGET cairn_fusion_messages AND TARGET cairn_mapper_node)
  cairn_tests(calib_config_patch SOURCES config_patch_test.cpp
    DEPS cairn::calib cairn_serial_driver cairn_fusion_messages cairn_mapper_node)
  target_include_directories(calib_config_patch_tests PRIVATE
    ${CMAKE_SOURCE_DIR}/processes/drivers/base ${CMAKE_SOURCE_DIR}/processes/drivers/lidar)
endif()
