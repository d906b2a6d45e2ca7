find_package(OpenCV REQUIRED COMPONENTS core imgcodecs videoio)
cairn_process(camera-driver SOURCES main.cpp frame_source.cpp DEPS cairn::drivers cairn::bus ${OpenCV_LIBS})
target_include_directories(cairn-camera-driver SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
