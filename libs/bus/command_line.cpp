#include "bus/command_line.h"

#include <cctype>

namespace cairn::bus {
namespace {

std::string joined(const std::vector<std::string>& words) {
  std::string text;
  for (const auto& word : words) text += (text.empty() ? "" : ", ") + word;
  return text;
}

}  // namespace

std::string statusChannelOf(const std::string& name) {
  std::string channel = "STATUS_" + name;
  for (char& c : channel) c = c == '-' ? '_' : static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return channel;
}

std::string helpText(const ProcessInfo& info) {
  std::string text = "cairn-" + info.program + (info.summary.empty() ? "" : ": " + info.summary) + "\n";
  if (!info.inputs.empty()) text += "channels in:  " + joined(info.inputs) + "\n";
  std::vector<std::string> outputs = info.outputs;
  outputs.push_back(statusChannelOf(info.program) + " (1 Hz)");
  text += "channels out: " + joined(outputs) + "\n";
  if (info.replaysLog()) text += "offline: --offline IN.lcmlog -o OUT.lcmlog runs the same handlers over a log, as fast as it can\n";
  if (info.generates()) text += "offline: --duration S -o OUT.lcmlog writes S seconds of log time as fast as it can\n";
  return text;
}

void addStandardFlags(CLI::App& app, const ProcessInfo& info, ProcessFlags& flags) {
  if (info.config) app.add_option("--config", flags.config_path, "YAML options file (required)")->check(CLI::ExistingFile);
  if (info.replaysLog()) {
    app.add_option("--offline", flags.offline_input, "run over this LCM log instead of the live bus")
        ->check(CLI::ExistingFile);
  }
  if (info.replaysLog() || info.generates()) {
    app.add_option("-o,--output", flags.offline_output, "offline: log to write published messages to");
  }
  if (info.generates()) {
    app.add_option("--duration", flags.duration_s, "offline without input: seconds of log time to generate")
        ->check(CLI::PositiveNumber);
    app.add_option("--start-utime", flags.start_utime, "log time at which a --duration run starts");
  }
  if (info.replaysLog() || info.generates()) {
    app.add_flag("--progress", flags.progress,
                 "offline: log time done of the total, x real time and ETA on stderr about once a second, also when "
                 "stderr is not a terminal (to a terminal it always comes)");
  }
  if (info.replaysLog()) app.add_flag("--copy-input", flags.copy_input, "offline: copy the input events to the output log too");
  app.add_option("--lcm-url", flags.lcm_url, "LCM URL (default $LCM_DEFAULT_URL or udpm with ttl=0)");
  app.add_option("--name", flags.name, "process name (status channel STATUS_<NAME>)");
  app.add_option("--log-level", flags.log_level, "trace, debug, info, warn, error")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error"}));
}

}  // namespace cairn::bus
