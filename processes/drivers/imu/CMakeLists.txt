cairn_process(imu-driver SOURCES main.cpp DEPS cairn_serial_driver)
