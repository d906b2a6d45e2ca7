# Device protocols and serial I/O for the driver processes and their emulators; no bus.
cairn_library(drivers
  SOURCES crc16.cpp serial_port.cpp pseudo_terminal.cpp device_link.cpp rplidar_protocol.cpp revolution_assembler.cpp
          base_protocol.cpp pwm_map.cpp witmotion.cpp nmea.cpp
  DEPS cairn::core)
cairn_tests(drivers
  SOURCES rplidar_protocol_test.cpp revolution_assembler_test.cpp base_protocol_test.cpp witmotion_test.cpp nmea_test.cpp
          serial_link_test.cpp fuzz_test.cpp
  DEPS cairn::drivers)
