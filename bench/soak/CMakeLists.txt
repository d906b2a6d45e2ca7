find_package(nlohmann_json REQUIRED)
# The soak's accounting (the load, the log, the report), apart so that it is unit-tested.
add_library(cairn_soak_report STATIC soak_report.cpp load_ledger.cpp load_messages.cpp)
target_include_directories(cairn_soak_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cairn_soak_report PUBLIC cairn::bus nlohmann_json::nlohmann_json)
cairn_process(bench-soak SOURCES soak.cpp DEPS cairn_soak_report cairn::test_support CLI11::CLI11)
cairn_tests(soak SOURCES load_ledger_test.cpp DEPS cairn_soak_report)
