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
# The calibrator campaign's pipeline on two short logs (bench/calib_campaign/campaign.py
# smoke): a clean log names nothing, a 6 % wider track is named, recovered within 3 sigma,
# and its patch worsens a robot without it (--apply).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME "integration: the calibrator campaign's pipeline on two short logs"
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/bench/calib_campaign/campaign.py --build ${CMAKE_BINARY_DIR}
      --work ${CMAKE_BINARY_DIR}/calib_campaign_smoke --duration 60 smoke
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties("integration: the calibrator campaign's pipeline on two short logs" PROPERTIES
    LABELS integration RUN_SERIAL TRUE)
endif()
