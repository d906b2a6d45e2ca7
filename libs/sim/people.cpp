#include "sim/people.h"

#include <algorithm>
#include <cmath>

#include "core/options_check.h"

namespace cairn::sim {

Crowd::Crowd(const std::vector<Person>& people) {
  for (const Person& person : people) {
    options::check(person, "person");
    Walker w{{}, {}, person.speed_mps, person.radius_m, person.start_s};
    for (const auto& p : person.path_xy_m) {
      const Eigen::Vector2d point(p[0], p[1]);
      w.along.push_back(w.points.empty() ? 0.0 : w.along.back() + (point - w.points.back()).norm());
      w.points.push_back(point);
    }
    walkers_.push_back(std::move(w));
  }
  setTime(0.0);
}

Eigen::Vector2d Crowd::positionOf(const Walker& w, double t_s) {
  const double length = w.along.back();
  if (length <= 0.0) return w.points.front();
  // There and back: a period of twice the path's length.
  double s = std::fmod(w.speed_mps * (t_s + w.start_s), 2.0 * length);
  if (s > length) s = 2.0 * length - s;
  const auto next = std::upper_bound(w.along.begin(), w.along.end(), s);
  if (next == w.along.end()) return w.points.back();
  const size_t i = static_cast<size_t>(next - w.along.begin());
  const double u = (s - w.along[i - 1]) / (w.along[i] - w.along[i - 1]);
  return w.points[i - 1] + u * (w.points[i] - w.points[i - 1]);
}

void Crowd::setTime(double t_s) {
  positions_.resize(walkers_.size());
  for (size_t i = 0; i < walkers_.size(); ++i) positions_[i] = positionOf(walkers_[i], t_s);
}

std::optional<double> Crowd::raycast(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                                     double max_range_m) const {
  std::optional<double> nearest;
  for (size_t i = 0; i < walkers_.size(); ++i) {
    // |origin + t d - c|^2 = r^2 with |d| = 1: t^2 + 2 b t + c = 0.
    const Eigen::Vector2d oc = origin - positions_[i];
    const double b = oc.dot(direction);
    const double c = oc.squaredNorm() - walkers_[i].radius_m * walkers_[i].radius_m;
    const double disc = b * b - c;
    if (c <= 0.0 || disc < 0.0) continue;  // inside the person, or missed
    const double t = -b - std::sqrt(disc);
    if (t >= 0.0 && t <= max_range_m && (!nearest || t < *nearest)) nearest = t;
  }
  return nearest;
}

bool Crowd::isFree(const Eigen::Vector2d& p, double radius_m) const {
  for (size_t i = 0; i < walkers_.size(); ++i) {
    if ((p - positions_[i]).norm() < radius_m + walkers_[i].radius_m) return false;
  }
  return true;
}

std::optional<double> WorldWithPeople::raycast(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                                               double max_range_m, Ray ray) const {
  const auto wall = world_->raycast(origin, direction, max_range_m, ray);
  const auto person = crowd_.raycast(origin, direction, wall ? *wall : max_range_m);
  return person ? person : wall;
}

}  // namespace cairn::sim
