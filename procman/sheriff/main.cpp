// cairn-sheriff --config configs/procman/FILE.yaml: publishes the deployment's orders,
// follows the deputies' reports, and takes commands from the terminal or a script.

#include "nodes/sheriff_node.h"

// What --help says.
const cairn::bus::ProcessInfo kInfo{
    "sheriff", "publishes a deployment's orders, follows the deputies, takes commands from the terminal or a script",
    {"PM_DEPUTY_INFO", "PM_OUTPUT", "PM_SHERIFF_COMMAND"},
    {"PM_ORDERS"},
    cairn::bus::kLiveOnly};

int main(int argc, char** argv) {
  cairn::procman::SheriffConsoleOptions console;
  return cairn::bus::runProcess(
      argc, argv, kInfo,
      [&](cairn::bus::Runtime& rt) {
        auto sheriff = std::make_shared<cairn::procman::Sheriff>(rt.loadOptions<cairn::procman::Deployment>());
        cairn::procman::attachSheriff(rt, sheriff, console);
      },
      [&](CLI::App& app) {
        app.add_option("--script", console.script_path, "commands to run in order, e.g. 'wait running drivers 20'");
        app.add_flag("--quit-after-script", console.quit_after_script, "exit once the script is done");
        app.add_flag("!--no-stdin", console.read_stdin, "do not read commands from standard input");
      });
}
