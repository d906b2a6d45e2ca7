cairn_process(lidar-driver SOURCES main.cpp rplidar_session.cpp DEPS cairn_serial_driver)
