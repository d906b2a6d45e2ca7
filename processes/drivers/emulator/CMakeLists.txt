cairn_process(device-emulator
  SOURCES main.cpp emulated_device.cpp lidar_emulator.cpp base_emulator.cpp imu_emulator.cpp gps_emulator.cpp
  DEPS cairn::drivers cairn::sim cairn::bus)
