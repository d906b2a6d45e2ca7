// cairn-deputy --host NAME: runs the commands that the sheriff's orders give this host.

#include "nodes/deputy_node.h"

// What --help says.
const cairn::bus::ProcessInfo kInfo{
    "deputy", "runs the commands the sheriff's orders give this host, and restarts them by their policy",
    {"PM_ORDERS"},
    {"PM_DEPUTY_INFO", "PM_OUTPUT"},
    cairn::bus::kLiveOnly,
    /*config=*/false};

int main(int argc, char** argv) {
  std::string host = "localhost";
  std::string log_dir = "logs/procman";
  return cairn::bus::runProcess(
      argc, argv, kInfo,
      [&](cairn::bus::Runtime& rt) {
        cairn::procman::attachDeputy(rt, std::make_shared<cairn::procman::Deputy>(host, log_dir + "/" + host));
      },
      [&](CLI::App& app) {
        app.add_option("--host", host, "the host name the orders use for this machine")->required();
        app.add_option("--log-dir", log_dir, "command output goes to LOG_DIR/HOST/NAME.log");
      });
}
