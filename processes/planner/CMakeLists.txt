# Message conversion is its own library so that its test needs no bus.
cairn_library(planner_messages SOURCES planner_messages.cpp DEPS cairn::planning cairn::bus)
target_include_directories(cairn_planner_messages PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
cairn_process(planner SOURCES main.cpp planner_node.cpp DEPS cairn::planner_messages cairn::bus)
cairn_tests(planner_messages SOURCES planner_messages_test.cpp planner_options_test.cpp DEPS cairn::planner_messages)
