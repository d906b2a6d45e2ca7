# The marker pipeline as processes: a simulated camera (with wheel odometry) and the
# detector. Marker poses come from cairn-localizer's ArUco mode (processes/localizer).
cairn_library(marker_messages SOURCES marker_messages.cpp DEPS cairn::markers cairn::lcmtypes)
target_include_directories(cairn_marker_messages PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
cairn_process(camera-sim SOURCES camera_sim_main.cpp DEPS cairn::marker_messages cairn::bus)
cairn_process(marker-detector SOURCES detector_main.cpp DEPS cairn::marker_messages cairn::bus)
cairn_tests(marker_messages SOURCES marker_messages_test.cpp DEPS cairn::marker_messages)
