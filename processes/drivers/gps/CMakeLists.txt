cairn_process(gps-driver SOURCES main.cpp DEPS cairn_serial_driver)
