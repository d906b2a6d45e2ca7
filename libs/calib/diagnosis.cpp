#include "calib/diagnosis.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"

namespace cairn::calib {

std::vector<std::string> causeNames() {
  return {"yaw_rate_radps", "abs_yaw_rate_radps", "speed_mps", "accel_mps2", "cos_heading",
          "sin_heading",    "x_m",                "y_m",       "path_m"};
}

double causeValue(const Window& w, const std::string& cause) {
  if (cause == "yaw_rate_radps") return w.yaw_rate_radps;
  if (cause == "abs_yaw_rate_radps") return std::abs(w.yaw_rate_radps);
  if (cause == "speed_mps") return w.speed_mps;
  if (cause == "accel_mps2") return w.accel_mps2;
  if (cause == "cos_heading") return std::cos(w.T_map_base0.yaw());
  if (cause == "sin_heading") return std::sin(w.T_map_base0.yaw());
  if (cause == "x_m") return w.T_map_base0.x();
  if (cause == "y_m") return w.T_map_base0.y();
  return w.path_m;
}

double residualValue(const WindowResidual& r, int component) {
  return component == kGyro ? r.gyro_rad : r.odometry[component];
}

std::vector<CauseRelation> relateToCauses(const std::vector<Window>& windows,
                                          const std::vector<WindowResidual>& residuals) {
  std::vector<CauseRelation> out;
  for (int c = 0; c < kNumComponents; ++c) {
    for (const std::string& cause : causeNames()) {
      double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
      for (size_t i = 0; i < windows.size(); ++i) {
        if (c == kGyro && !residuals[i].has_gyro) continue;
        if (c < kHeading && !residuals[i].translation_constrained) continue;
        const double x = causeValue(windows[i], cause), y = residualValue(residuals[i], c);
        n += 1;
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
        syy += y * y;
      }
      CauseRelation relation{componentName(c), cause, 0.0, 0.0, static_cast<int>(n)};
      const double vx = sxx - sx * sx / std::max(n, 1.0), vy = syy - sy * sy / std::max(n, 1.0);
      const double cxy = sxy - sx * sy / std::max(n, 1.0);
      if (n > 2 && vx > 1e-12 && vy > 1e-18) {
        relation.slope = cxy / vx;
        relation.r2 = cxy * cxy / (vx * vy);
      }
      out.push_back(relation);
    }
  }
  return out;
}

double slopeT(const CauseRelation& r) {
  if (r.count < 3 || r.r2 >= 1.0) return r.r2 >= 1.0 ? 1e9 : 0.0;
  return std::sqrt(r.r2 * (r.count - 2) / (1.0 - r.r2));
}

std::vector<Lack> strongRelations(const std::vector<CauseRelation>& relations, double min_r2, double min_t) {
  std::vector<Lack> out;
  for (const CauseRelation& r : relations) {
    const double t = slopeT(r);
    if (r.r2 >= min_r2 && t >= min_t) out.push_back({r, t, "", 0.0, ""});
  }
  std::sort(out.begin(), out.end(), [](const Lack& a, const Lack& b) { return a.relation.r2 > b.relation.r2; });
  return out;
}

namespace {

// Yaw rate on a uniform grid by central differences of the heading.
std::vector<double> slamYawRate(const std::vector<TimedPose>& ref, double t0, double step, size_t n) {
  std::vector<double> out(n, 0.0);
  size_t j = 0;
  for (size_t i = 0; i < n; ++i) {
    const double t = t0 + step * static_cast<double>(i);
    while (j + 2 < ref.size() && ref[j + 1].t_s < t) ++j;
    if (j + 1 >= ref.size()) break;
    const double dt = ref[j + 1].t_s - ref[j].t_s;
    if (dt > 0) out[i] = angleDiff(ref[j + 1].pose.yaw(), ref[j].pose.yaw()) / dt;
  }
  return out;
}

double correlation(const std::vector<double>& a, const std::vector<double>& b, long shift) {
  double n = 0, sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  for (long i = 0; i < static_cast<long>(a.size()); ++i) {
    const long k = i - shift;
    if (k < 0 || k >= static_cast<long>(b.size())) continue;
    n += 1;
    sa += a[i];
    sb += b[k];
    saa += a[i] * a[i];
    sbb += b[k] * b[k];
    sab += a[i] * b[k];
  }
  const double va = saa - sa * sa / n, vb = sbb - sb * sb / n;
  return (n > 2 && va > 0 && vb > 0) ? (sab - sa * sb / n) / std::sqrt(va * vb) : 0.0;
}

}  // namespace

LagEstimate yawRateLag(const std::vector<TimedPose>& ref, const WheelTrack& wheels, double track_width_m,
                       double max_lag_s, double step_s) {
  LagEstimate out;
  if (ref.size() < 10 || wheels.points().size() < 10) return out;
  // Rates averaged over the scan spacing so that both signals are equally smooth.
  const double t0 = std::max(ref.front().t_s, wheels.points().front().t_s) + max_lag_s;
  const double t1 = std::min(ref.back().t_s, wheels.points().back().t_s) - max_lag_s;
  if (t1 <= t0) return out;
  const size_t n = static_cast<size_t>((t1 - t0) / step_s);
  const std::vector<double> slam = slamYawRate(ref, t0, step_s, n);
  const double smooth = (ref.back().t_s - ref.front().t_s) / static_cast<double>(ref.size() - 1);
  std::vector<double> odom(n, 0.0);
  for (size_t i = 0; i < n; ++i) {
    const double t = t0 + step_s * static_cast<double>(i);
    const auto a = wheels.at(t - 0.5 * smooth), b = wheels.at(t + 0.5 * smooth);
    odom[i] = ((b.right_m - a.right_m) - (b.left_m - a.left_m)) / track_width_m / smooth;
  }
  const long max_shift = static_cast<long>(std::lround(max_lag_s / step_s));
  long best = 0;
  double best_c = -2.0;
  std::vector<double> c(static_cast<size_t>(2 * max_shift + 1));
  for (long s = -max_shift; s <= max_shift; ++s) {
    c[static_cast<size_t>(s + max_shift)] = correlation(slam, odom, s);
    if (c[static_cast<size_t>(s + max_shift)] > best_c) {
      best_c = c[static_cast<size_t>(s + max_shift)];
      best = s;
    }
  }
  double refined = static_cast<double>(best);
  if (best > -max_shift && best < max_shift) {  // parabola through the peak and its neighbours
    const double cm = c[static_cast<size_t>(best - 1 + max_shift)], c0 = best_c,
                 cp = c[static_cast<size_t>(best + 1 + max_shift)];
    const double denominator = cm - 2.0 * c0 + cp;
    if (denominator < 0) refined += 0.5 * (cm - cp) / denominator;
  }
  out.lag_s = refined * step_s;
  out.correlation = best_c;
  out.valid = true;
  return out;
}

}  // namespace cairn::calib
