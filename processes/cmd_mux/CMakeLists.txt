cairn_process(cmd-mux SOURCES main.cpp DEPS cairn::planning cairn::bus spdlog::spdlog)
target_include_directories(cairn-cmd-mux PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
cairn_tests(cmd_mux_options SOURCES cmd_mux_options_test.cpp DEPS cairn::planning)
target_include_directories(cmd_mux_options_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
