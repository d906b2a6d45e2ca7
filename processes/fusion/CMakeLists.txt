# Message conversion is its own library so that its test and the bench need no bus.
cairn_library(fusion_messages SOURCES fusion_messages.cpp DEPS cairn::fusion cairn::lcmtypes)
target_include_directories(cairn_fusion_messages PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
cairn_process(fusion SOURCES main.cpp fusion_node.cpp DEPS cairn::fusion_messages cairn::bus)
cairn_tests(fusion_messages SOURCES fusion_messages_test.cpp DEPS cairn::fusion_messages)
