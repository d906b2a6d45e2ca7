# Readers and writers of recorded data and of benchmark files. Plain structs out, no LCM.
find_package(BZip2 REQUIRED)
find_package(ZLIB REQUIRED)
cairn_library(io
  SOURCES skips.cpp time_line.cpp tokens.cpp line_reader.cpp text_records.cpp bz2.cpp bag_record.cpp bag_reader.cpp ros_messages.cpp
          carmen_parse.cpp carmen_reader.cpp mines_reader.cpp pose_graph_reader.cpp pose_graph_writer.cpp relations_reader.cpp tum.cpp
          map_server.cpp
  DEPS cairn::core BZip2::BZip2 ZLIB::ZLIB)
cairn_tests(io
  SOURCES test_support.cpp bag_reader_test.cpp ros_messages_test.cpp carmen_reader_test.cpp mines_reader_test.cpp
          pose_graph_reader_test.cpp pose_graph_writer_test.cpp relations_reader_test.cpp tum_test.cpp map_server_test.cpp
          time_line_test.cpp
  DEPS cairn::io BZip2::BZip2 ZLIB::ZLIB)

# Pose graphs with point landmarks (iSAM LANDMARK, g2o VERTEX_XY / EDGE_SE2_XY).
target_sources(cairn_io PRIVATE landmark_graph_reader.cpp landmark_graph_writer.cpp)
target_sources(io_tests PRIVATE landmark_graph_reader_test.cpp)
