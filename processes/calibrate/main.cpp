// cairn-calibrate: finds the effects the declared robot model lacks in a recorded log,
// re-estimates them jointly, reruns SLAM with the extended model and reports the error
// before and after:
//   cairn-calibrate --log LOG.lcmlog --config configs/calib/sim --report OUT_DIR
// and scores a patch found on one log on another log of the same robot:
//   cairn-calibrate --log OTHER.lcmlog --config configs/calib/sim --apply OUT_DIR/config_patch.yaml --report DIR

#include <unistd.h>

#include <filesystem>

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "apply.h"
#include "calibration_loop.h"
#include "core/options.h"

namespace {

std::string besideThisExecutable(const std::string& name) {
  std::error_code error;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? name : (self.parent_path() / name).string();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cairn-calibrate: find, fit and report the effects the declared model lacks", "cairn-calibrate"};
  cairn::calibrate::LoopRequest request;
  std::string report_dir;
  request.mapper_executable = besideThisExecutable("cairn-mapper");
  app.add_option("--log", request.log_path, "LCM log recorded with the declared model")->required()->check(CLI::ExistingFile);
  app.add_option("--config", request.config_dir, "directory with odometry.yaml, mapper.yaml, calibrate.yaml")
      ->required()->check(CLI::ExistingDirectory);
  app.add_option("--report", report_dir, "directory for report.json, report.md, config_patch.yaml and plots")->required();
  app.add_option("--mapper", request.mapper_executable, "the cairn-mapper to run (default: beside this program)");
  app.add_option("--reference", request.reference_path,
                 "shortcut: a TUM trajectory cairn-mapper made from LOG with the declared configs; one pass "
                 "against it, SLAM not rerun")
      ->check(CLI::ExistingFile);
  std::string apply_patch;
  app.add_option("--apply", apply_patch,
                 "score this config_patch.yaml (found on another log of the same robot) on LOG instead of "
                 "calibrating: before = declared, after = patched; writes REPORT/apply_report.{json,md}")
      ->check(CLI::ExistingFile);
  app.add_flag("--keep-work", request.keep_work, "keep the rewritten logs in REPORT/work");
  CLI11_PARSE(app, argc, argv);
  spdlog::set_default_logger(spdlog::stderr_color_st("stderr"));
  request.work_dir = (std::filesystem::path(report_dir) / "work").string();
  try {
    if (!apply_patch.empty()) {
      const cairn::calib::TransferReport report = cairn::calibrate::runApply(request, apply_patch);
      cairn::calib::writeTransferReport(report, report_dir);
      const auto& before = report.declared_on_patched.all, after = report.patched_on_patched.all;
      spdlog::info("calibrate: --apply: odometry translation RMSE {:.4f} -> {:.4f} m, heading {:.3f} -> {:.3f} deg over "
                   "{} windows against the patched model's SLAM; report in {}",
                   before.translation_rmse_m, after.translation_rmse_m, before.heading_rmse_deg,
                   after.heading_rmse_deg, after.windows, report_dir);
      return 0;
    }
    const cairn::calib::LoopReport report = cairn::calibrate::runLoop(request);
    cairn::calib::writeReport(report, report_dir);
    const auto& r = report.final;
    std::string names;
    for (const auto& e : r.effects) names += (names.empty() ? "" : ", ") + e.name;
    spdlog::info("calibrate: effects: {}; held-out odometry translation RMSE {:.4f} -> {:.4f} m, heading {:.3f} -> "
                 "{:.3f} deg; report in {}",
                 names.empty() ? "none significant" : names, r.before.translation_rmse_m, r.after.translation_rmse_m,
                 r.before.heading_rmse_deg, r.after.heading_rmse_deg, report_dir);
    return 0;
  } catch (const cairn::options::Error& e) {
    spdlog::error("{}", e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("calibrate: {}", e.what());
    return 1;
  }
}
