# Message conversion and the odometry buffer are their own library so their tests need no bus.
cairn_library(localizer_messages SOURCES localizer_messages.cpp odometry_buffer.cpp
  DEPS cairn::localization cairn::bus cairn::lcmtypes)
target_include_directories(cairn_localizer_messages PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
cairn_process(localizer SOURCES main.cpp localizer_node.cpp DEPS cairn::localizer_messages cairn::bus)
cairn_tests(localizer SOURCES localizer_messages_test.cpp odometry_buffer_test.cpp DEPS cairn::localizer_messages)

# The ArUco mode (processes/markers' message conversion, libs/markers), unless CAIRN_EXCLUDE
# leaves the markers folders out.
if(TARGET cairn::markers)
  target_sources(cairn-localizer PRIVATE aruco_node.cpp)
  target_link_libraries(cairn-localizer PRIVATE cairn::marker_messages cairn::markers)
  target_compile_definitions(cairn-localizer PRIVATE CAIRN_LOCALIZER_ARUCO)
endif()

# Maps for the localizer from the simulator's world or a mapper log (tests, bench, real data).
cairn_library(localizer_maps SOURCES world_map.cpp map_in_log.cpp DEPS cairn::localization cairn::sim cairn::bus cairn::lcmtypes)
target_include_directories(cairn_localizer_maps PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
cairn_process(map-export SOURCES map_export_main.cpp DEPS cairn::localizer_maps)
