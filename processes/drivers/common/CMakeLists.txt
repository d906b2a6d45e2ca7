add_library(cairn_serial_driver STATIC serial_driver.cpp)
target_include_directories(cairn_serial_driver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cairn_serial_driver PUBLIC cairn::drivers cairn::bus)
