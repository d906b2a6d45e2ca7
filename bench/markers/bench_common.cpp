#include "bench_common.h"

#include <iomanip>
#include <sstream>

#include "core/angles.h"

namespace cairn::markers {

SplitScore scoreFrames(const std::vector<Frame>& frames, const std::function<LocalizationResult(const Frame&)>& localize) {
  std::vector<Pose2> truth, predicted;
  const auto t0 = Clock::now();
  for (const auto& frame : frames) {
    const LocalizationResult result = localize(frame);
    if (!result.ok()) continue;
    truth.push_back(frame.truth);
    predicted.push_back(result.T_field_base);
  }
  SplitScore s;
  s.seconds_per_frame = secondsSince(t0) / static_cast<double>(std::max<size_t>(frames.size(), 1));
  s.metrics = poseMetrics(truth, predicted);
  s.coverage = frames.empty() ? 0.0 : static_cast<double>(truth.size()) / static_cast<double>(frames.size());
  return s;
}

nlohmann::json toJson(const RegressionMetrics& m) {
  return {{"mae", m.mae}, {"rmse", m.rmse}, {"nrmse", m.nrmse}, {"r2", m.r2}, {"n", m.n}};
}

nlohmann::json toJson(const SplitScore& s) {
  return {{"x", toJson(s.metrics.x)}, {"y", toJson(s.metrics.y)}, {"yaw", toJson(s.metrics.yaw)},
          {"coverage", s.coverage}, {"seconds_per_frame", s.seconds_per_frame}, {"objective", s.metrics.objective()}};
}

std::string fixed(double value, int decimals) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(decimals) << value;
  return out.str();
}

std::string maeCell(const PoseMetrics& m) {
  if (m.x.n == 0) return "–";
  return fixed(m.x.mae * 1e3, 2) + " / " + fixed(m.y.mae * 1e3, 2) + " / " + fixed(radToDeg(m.yaw.mae), 2);
}

}  // namespace cairn::markers
