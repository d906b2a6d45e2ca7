find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
cairn_library(web SOURCES web_server.cpp DEPS Boost::headers Threads::Threads)
cairn_tests(web SOURCES web_server_test.cpp DEPS cairn::web)
