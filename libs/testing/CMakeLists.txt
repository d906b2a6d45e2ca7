add_library(cairn_testing_main STATIC catch_main.cpp)
target_include_directories(cairn_testing_main PUBLIC ${CMAKE_SOURCE_DIR}/libs)
target_link_libraries(cairn_testing_main PUBLIC Catch2::Catch2 Eigen3::Eigen)
add_library(cairn::testing_main ALIAS cairn_testing_main)
