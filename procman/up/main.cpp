// cairn-procman up FILE: the sheriff and a deputy for every host in one process, for
// running a whole deployment on one machine. Ctrl-C stops everything.

#include <cstring>
#include <vector>

#include "nodes/deputy_node.h"
#include "nodes/sheriff_node.h"

// What --help says.
const cairn::bus::ProcessInfo kInfo{
    "procman", "up FILE: the sheriff and a deputy for every host in one process, a whole deployment on one machine",
    {"PM_DEPUTY_INFO", "PM_OUTPUT", "PM_SHERIFF_COMMAND", "PM_ORDERS"},
    {"PM_ORDERS", "PM_DEPUTY_INFO", "PM_OUTPUT"},
    cairn::bus::kLiveOnly};

int main(int argc, char** argv) {
  // "cairn-procman up FILE [flags]" is "--config FILE [flags]" for the runtime (--help too).
  if (argc < 2) {
    std::fprintf(stderr, "usage: cairn-procman up configs/procman/FILE.yaml [OPTIONS] (--help for the options)\n");
    return 2;
  }
  std::vector<char*> args{argv[0]};
  int first = 1;
  if (argc >= 3 && std::strcmp(argv[1], "up") == 0) {
    args.insert(args.end(), {const_cast<char*>("--config"), argv[2]});
    first = 3;
  }
  for (int i = first; i < argc; ++i) args.push_back(argv[i]);
  cairn::procman::SheriffConsoleOptions console;
  std::string log_dir = "logs/procman";
  return cairn::bus::runProcess(
      static_cast<int>(args.size()), args.data(), kInfo,
      [&](cairn::bus::Runtime& rt) {
        auto sheriff = std::make_shared<cairn::procman::Sheriff>(rt.loadOptions<cairn::procman::Deployment>());
        cairn::procman::attachDeputy(rt, std::make_shared<cairn::procman::Deputy>("*", log_dir + "/local"));
        cairn::procman::attachSheriff(rt, sheriff, console);
      },
      [&](CLI::App& app) {
        app.add_option("--script", console.script_path, "sheriff commands to run in order");
        app.add_flag("--quit-after-script", console.quit_after_script, "exit once the script is done");
        app.add_flag("!--no-stdin", console.read_stdin, "do not read commands from standard input");
        app.add_option("--log-dir", log_dir, "command output goes to LOG_DIR/local/NAME.log");
      });
}
