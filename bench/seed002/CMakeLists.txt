find_package(nlohmann_json REQUIRED)
# The arrival error at the goal with the default deployment live (arrival.sh drives it).
cairn_process(bench-seed002-arrival SOURCES arrival.cpp DEPS cairn::bus cairn::test_support nlohmann_json::nlohmann_json CLI11::CLI11)
