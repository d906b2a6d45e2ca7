cairn_integration_test(drivers_process_test SOURCES drivers_process_test.cpp driver_rig.cpp DEPS cairn::bus
  NEEDS cairn-device-emulator cairn-lidar-driver cairn-base-driver cairn-imu-driver cairn-gps-driver cairn-camera-driver)
# The stack test needs the mapper; a partial build without it (CAIRN_EXCLUDE) skips it.
if(TARGET cairn-mapper)
cairn_integration_test(drivers_stack_test SOURCES drivers_stack_test.cpp driver_rig.cpp DEPS cairn::bus cairn::core
  NEEDS cairn-device-emulator cairn-lidar-driver cairn-base-driver cairn-mapper)
endif()
