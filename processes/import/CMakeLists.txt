# The importers as a library, so that the tests run them without a process.
add_library(cairn_import STATIC import_sink.cpp plausible.cpp progress.cpp to_msg.cpp summary.cpp bag_import.cpp
                                carmen_import.cpp mines_import.cpp)
target_include_directories(cairn_import PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cairn_import PUBLIC cairn::io cairn::bus)
cairn_process(import SOURCES main.cpp DEPS cairn_import CLI11::CLI11 spdlog::spdlog)
cairn_tests(import SOURCES import_test.cpp ${CMAKE_SOURCE_DIR}/libs/io/test_support.cpp DEPS cairn_import)
