find_package(nlohmann_json REQUIRED)
find_package(msgpack REQUIRED CONFIG)
add_library(cairn_dashboard_node STATIC
  dashboard_node.cpp dashboard_access.cpp dashboard_view.cpp frames.cpp table_frames.cpp session_frames.cpp map_tiles.cpp
  channel_meter.cpp browser_commands.cpp message_paths.cpp plot_sampler.cpp log_index.cpp playback.cpp static_assets.cpp frame_alignment.cpp)
target_include_directories(cairn_dashboard_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cairn_dashboard_node PUBLIC cairn::bus cairn::web nlohmann_json::nlohmann_json msgpackc-cxx)
cairn_process(dashboard SOURCES main.cpp DEPS cairn_dashboard_node)
cairn_tests(dashboard SOURCES dashboard_test.cpp message_paths_test.cpp frame_alignment_test.cpp playback_test.cpp
  static_assets_test.cpp DEPS cairn_dashboard_node)
