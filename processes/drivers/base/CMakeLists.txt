cairn_process(base-driver SOURCES main.cpp base_session.cpp DEPS cairn_serial_driver cairn::sensors)
