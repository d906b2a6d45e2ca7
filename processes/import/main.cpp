// cairn-import: a recording (ROS bag, CARMEN log, Mines .dat) -> an LCM log on the
// standard channels, stamped with the recording's own times.
//
//   cairn-import intel.sort.bag -o intel.lcmlog [--format bag] [--config mount.yaml]

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "importers.h"
#include "summary.h"

namespace {

using ImportFn = void (*)(const std::string&, const cairn::import::ImportSettings&, cairn::import::ImportSink&,
                          cairn::import::Progress&);

const std::map<std::string, ImportFn> kImporters = {
    {"bag", cairn::import::importBag}, {"carmen", cairn::import::importCarmen}, {"mines", cairn::import::importMines}};

std::string formatFromPath(const std::string& path) {
  auto endsWith = [&path](const std::string& s) {
    return path.size() >= s.size() && path.compare(path.size() - s.size(), s.size(), s) == 0;
  };
  if (endsWith(".bag")) return "bag";
  if (endsWith(".clf") || endsWith(".log") || endsWith(".log.gz") || endsWith(".clf.gz")) return "carmen";
  if (endsWith(".dat")) return "mines";
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cairn-import: convert a recording into an LCM log", "cairn-import"};
  std::string input, output, format, config_path;
  double reorder_window_s = 1.0;
  app.add_option("input", input, "ROS bag (.bag), CARMEN log (.clf, .log, .log.gz) or Mines log (.dat)")
      ->required()->check(CLI::ExistingFile);
  app.add_option("-o,--output", output, "LCM log to write")->required();
  app.add_option("--format", format, "input format (default: from the file name)")
      ->check(CLI::IsMember({"bag", "carmen", "mines"}));
  app.add_option("--config", config_path, "YAML with the lidar mount (lidar: {x_m, y_m, yaw_rad})")
      ->check(CLI::ExistingFile);
  app.add_option("--reorder-window", reorder_window_s,
                 "stamps up to this many seconds behind the latest on their channel are reordered, not dropped")
      ->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);
  spdlog::set_default_logger(spdlog::stderr_color_st("stderr"));  // stdout carries the results

  if (format.empty()) format = formatFromPath(input);
  if (format.empty()) {
    spdlog::error("{}: cannot tell the format from the file name; pass --format bag|carmen|mines", input);
    return 2;
  }
  try {
    cairn::import::ImportSettings settings;
    if (!config_path.empty()) {
      const auto config = cairn::options::loadFile<cairn::import::ImportConfig>(config_path);
      settings.T_base_laser = cairn::Pose2(config.lidar.x_m, config.lidar.y_m, config.lidar.yaw_rad);
    }
    const auto start = std::chrono::steady_clock::now();
    const auto input_bytes = static_cast<int64_t>(std::filesystem::file_size(input));
    cairn::import::ImportSink sink(cairn::secondsToUtime(reorder_window_s));
    cairn::import::Progress progress(input_bytes);
    kImporters.at(format)(input, settings, sink, progress);
    progress.finish();
    sink.writeLog(output);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fputs(cairn::import::summary(input, sink, static_cast<double>(input_bytes) / 1e6, seconds).c_str(), stdout);
    if (sink.channels().empty()) {
      spdlog::error("{}: no message could be imported", input);
      return 1;
    }
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
