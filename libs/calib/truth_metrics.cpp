#include "calib/truth_metrics.h"

#include <cmath>

#include "core/angles.h"
#include "eval/ate.h"

namespace cairn::calib {

TruthMetrics truthMetrics(const io::Trajectory& estimate, const io::Trajectory& ground_truth, double relation_span_s) {
  TruthMetrics m;
  if (estimate.size() < 2 || ground_truth.size() < 2) return m;
  const eval::LookupOptions lookup{eval::Lookup::kInterpolate, 50'000};
  const eval::AteResult ate = eval::evaluateAte(estimate, ground_truth, lookup);
  if (ate.used < 2) return m;
  m.available = true;
  m.ate_rmse_m = ate.rmse_m;
  m.ate_heading_rmse_deg = ate.rmse_rot_deg;
  size_t missing = 0;
  std::vector<Utime> stamps;
  for (const auto& p : estimate) stamps.push_back(p.utime);
  const io::Trajectory truth = eval::sampleAt(ground_truth, stamps, lookup, &missing);
  io::Trajectory est;
  size_t j = 0;
  for (const auto& t : truth) {  // the estimate poses that have truth, in order
    while (j < estimate.size() && estimate[j].utime < t.utime) ++j;
    if (j < estimate.size() && estimate[j].utime == t.utime) est.push_back(estimate[j]);
  }
  if (est.size() != truth.size()) return m;
  double t2 = 0, h2 = 0;
  size_t b = 0;
  for (size_t a = 0; a < est.size(); ++a) {
    while (b < est.size() && utimeToSeconds(est[b].utime - est[a].utime) < relation_span_s) ++b;
    if (b >= est.size()) break;
    const Pose2 de = est[a].pose.between(est[b].pose), dt = truth[a].pose.between(truth[b].pose);
    const double e = (de.translation() - dt.translation()).norm(), h = angleDiff(de.yaw(), dt.yaw());
    t2 += e * e;
    h2 += h * h;
    ++m.relations;
  }
  if (m.relations > 0) {
    m.relation_translation_rmse_m = std::sqrt(t2 / m.relations);
    m.relation_heading_rmse_deg = radToDeg(std::sqrt(h2 / m.relations));
  }
  return m;
}

}  // namespace cairn::calib
