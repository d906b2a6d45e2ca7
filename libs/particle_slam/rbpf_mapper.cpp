#include "particle_slam/rbpf_mapper.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "core/angles.h"
#include "core/options_check.h"

namespace cairn::particle_slam {
namespace {

// An alternative increment needs a match scoring at least this fraction of the last scan's
// (MIT CSAIL's stall-then-jump: 0.58).
constexpr double kGoodMatchFraction = 0.7;

}  // namespace

RbpfMapper::RbpfMapper(const RbpfOptions& options)
    : options_(options::checked(options, "particle filter mapper options")),
      filter_(options.filter),
      matcher_(options.filter.scan_matcher),
      refine_matcher_([&] {
        ScanMatcherOptions o = options.filter.scan_matcher;
        if (options.update.refine_sigma > 0.0) o.sigma = options.update.refine_sigma;
        return o;
      }()) {}

void RbpfMapper::addOdometry(Utime utime, const Pose2& T_odom_base) {
  if (!odometry_.empty() && utime <= odometry_.back().first) return;  // out of order: keep the older
  // Scans before the first odometry stood still: the next increment starts here, not at
  // the odometry frame's origin.
  if (odometry_.empty()) last_scan_odometry_ = T_odom_base;
  odometry_.emplace_back(utime, T_odom_base);
}

std::optional<Pose2> RbpfMapper::odometryAt(Utime utime) const {
  if (odometry_.empty()) return std::nullopt;
  if (utime <= odometry_.front().first) return odometry_.front().second;
  if (utime >= odometry_.back().first) return odometry_.back().second;
  const auto after = std::lower_bound(odometry_.begin(), odometry_.end(), utime,
                                      [](const auto& sample, Utime t) { return sample.first < t; });
  const auto before = after - 1;
  const double t = static_cast<double>(utime - before->first) / static_cast<double>(after->first - before->first);
  return Pose2::interpolate(before->second, after->second, t);
}

Pose2 RbpfMapper::chooseIncrement(Utime utime, const Pose2& measured, const MatchScan& scan,
                                  std::optional<Pose2>* match) {
  match->reset();
  const RbpfExtraPredictionOptions& extra = options_.extra_predictions;
  const bool match_between = options_.update.match_between_steps;
  if (scan.empty() || !filter_.initialized() || scans_.empty()) return measured;
  const bool moved = std::hypot(measured.x(), measured.y()) > 0.5 * options_.filter.resolution_m;
  const double dt_s = utimeToSeconds(utime - scans_.back().utime);
  const bool try_reversed = extra.reversed_odometry.enabled && moved &&
                            plausibleVelocityChange(OdometryMotionModel::reversed(measured), dt_s);
  const bool try_constant_velocity = extra.constant_velocity.enabled && last_increment_dt_s_ > 0.0;
  if (!match_between && !try_reversed && !try_constant_velocity) return measured;
  const auto from = poseAt(scans_.back().utime);
  if (!from) return measured;
  const Particle& best = filter_.particles()[static_cast<size_t>(filter_.bestIndex())];
  const double per_beam = 1.0 / static_cast<double>(scan.ends.size());
  // Every guess is matched; the measured one's match stands unless another guess's scores
  // min_score_gain more per beam. The increment kept is then the guess nearest the match
  // that stands: hill climbing from the measured guess often finds the true pose on its
  // own, and the filter's steps need the right increment as well as the right scan pose.
  struct Guess {
    Pose2 increment;
    int* counter;
    double min_score_gain;
  };
  std::vector<Guess> guesses = {{measured, nullptr, 0.0}};
  if (try_reversed) {
    guesses.push_back({OdometryMotionModel::reversed(measured), &num_reversed_,
                       extra.reversed_odometry.min_score_gain});
  }
  if (try_constant_velocity) {
    const double t = std::min(utimeToSeconds(utime - scans_.back().utime) / last_increment_dt_s_, 2.0);
    guesses.push_back({Pose2::exp(t * last_increment_.log()), &num_constant_velocity_,
                       extra.constant_velocity.min_score_gain});
  }
  Pose2 best_match;
  double measured_score = 0.0, best_score = 0.0;
  for (size_t g = 0; g < guesses.size(); ++g) {
    Pose2 candidate;
    const double score = matcher_.optimize(best.map, *from * guesses[g].increment, scan, &candidate) * per_beam;
    if (g == 0) {
      measured_score = best_score = score;
      best_match = candidate;
    } else if (score > measured_score + guesses[g].min_score_gain && score > best_score) {
      best_score = score;
      best_match = candidate;
    }
  }
  // GMapping's flat score stops hill climbing a few cm from the optimum, as much as a slow
  // back-up moves: the match that stands is refined with the sharper score before it
  // decides the increment (and places the scan).
  if (options_.update.refine_sigma > 0.0) {
    const Pose2 coarse = best_match;
    refine_matcher_.optimize(best.map, coarse, scan, &best_match);
  }
  if (options_.update.refine_lines.iterations > 0) {
    const Pose2 coarse = best_match;
    if (matcher_.refineToLines(best.map, coarse, scan, options_.update.refine_lines, &best_match)) ++num_line_refined_;
  }
  const Pose2 implied = from->between(best_match);
  auto distance = [&](const Pose2& increment) {
    return std::hypot(implied.x() - increment.x(), implied.y() - increment.y()) +
           0.5 * std::abs(wrapAngle(implied.yaw() - increment.yaw()));  // 0.5 m per rad
  };
  // Another guess replaces the measured increment only when the match is clearly off the
  // measured one (beyond 3 sigma of the motion model's noise and one cell) and at most half
  // as far from that guess. A two-cell floor ignores Freiburg 079's slow back-ups while
  // turning (1.33 m instead of 0.100 m at 30 particles).
  const double off = OdometryMotionModel(options_.filter.motion_model).clearlyOffM(measured, extra.clearly_off_floor_m);
  // And the match must be about as good as the previous scan's: when both guesses are far
  // off (odometry that stalled, then jumped) the better of two bad matches proves nothing.
  size_t chosen = 0;
  const double measured_distance = distance(measured);
  const bool good_match = last_match_score_ < 0.0 || best_score >= kGoodMatchFraction * last_match_score_;
  last_match_score_ = best_score;
  if (measured_distance > off && good_match) {
    for (size_t g = 1; g < guesses.size(); ++g) {
      const double d = distance(guesses[g].increment);
      if (d < 0.5 * measured_distance && d < distance(guesses[chosen].increment)) chosen = g;
    }
  }
  if (guesses[chosen].counter != nullptr) ++*guesses[chosen].counter;
  if (best_score * static_cast<double>(scan.ends.size()) > options_.filter.minimum_score) {
    *match = best_match;
  }
  return guesses[chosen].increment;
}

bool RbpfMapper::plausibleVelocityChange(const Pose2& increment, double dt_s) const {
  const double max_acceleration = options_.extra_predictions.max_acceleration_mps2;
  if (max_acceleration <= 0.0 || dt_s <= 0.0 || last_increment_dt_s_ <= 0.0) return true;
  // Both velocities in the frame of the last scan.
  const Eigen::Vector2d v_previous =
      Pose2(0.0, 0.0, -last_increment_.yaw()) * (last_increment_.translation() / last_increment_dt_s_);
  const Eigen::Vector2d v = increment.translation() / dt_s;
  return (v - v_previous).norm() <= max_acceleration * dt_s;
}

mapping::ScanResult RbpfMapper::addScan(Utime utime, const mapping::RangeData& scan_base) {
  mapping::ScanResult result;
  if (!scans_.empty() && utime <= scans_.back().utime) {
    ++num_dropped_scans_;
    result.status = mapping::ScanStatus::kOutOfOrder;
    if (auto pose = poseAt(scans_.back().utime)) result.T_map_base = result.T_local_base = *pose;
    return result;
  }
  const ParticleFilterOptions& f = options_.filter;
  const MatchScan scan = makeMatchScan(scan_base, f.max_usable_range_m, f.scan_matcher.beam_skip, f.resolution_m);
  const Pose2 odometry = odometryAt(utime).value_or(last_scan_odometry_);
  std::optional<Pose2> match;  // this scan against the best particle's map, from the chosen increment
  if (!scans_.empty()) {
    const double dt_s = utimeToSeconds(utime - scans_.back().utime);
    const Pose2 moved = chooseIncrement(utime, last_scan_odometry_.between(odometry), scan, &match);
    corrected_odometry_ = corrected_odometry_ * moved;
    last_increment_ = moved;
    last_increment_dt_s_ = dt_s;
    linear_since_step_ += std::hypot(moved.x(), moved.y());
    angular_since_step_ += std::abs(moved.yaw());
    if (filter_.initialized()) filter_.predict(moved, dt_s);
  }
  last_scan_odometry_ = odometry;
  const bool has_points = !scan_base.returns.empty();
  const UpdateGateOptions& gate = options_.update;
  bool step = false;
  if (has_points && !filter_.initialized()) {
    filter_.initialize(Pose2(), scan_base);
    steps_.push_back({utime, corrected_odometry_});
    step = true;
  } else if (has_points && filter_.initialized()) {
    const double since_s = utimeToSeconds(utime - steps_.back().utime);
    step = linear_since_step_ >= gate.linear_update_m || angular_since_step_ >= gate.angular_update_rad ||
           (gate.temporal_update_s >= 0.0 && since_s >= gate.temporal_update_s);
    if (step) {
      // The motion since the last step as the scans between steps tracked it on the best
      // particle's map: this scan's match, relative to that particle's last step pose.
      std::optional<Pose2> tracked;
      if (gate.match_between_steps && match) tracked = bestPath()[steps_.size() - 1].between(*match);
      const StepStats stats =
          filter_.update(steps_.back().T_odom_base.between(corrected_odometry_), since_s, scan_base, tracked);
      steps_.push_back({utime, corrected_odometry_});
      num_fallbacks_ += stats.num_fallbacks;
      num_matched_ += stats.num_matched;
      num_tracked_ += stats.num_tracked;
      last_neff_ = stats.effective_sample_size;
      result.match_score = stats.best_score;
    }
  }
  if (step) {
    linear_since_step_ = 0.0;
    angular_since_step_ = 0.0;
  }
  Pose2 T_step_base;
  if (!step && !steps_.empty()) {
    T_step_base = steps_.back().T_odom_base.between(corrected_odometry_);
    if (has_points && gate.match_between_steps && match) {
      T_step_base = bestPath()[steps_.size() - 1].between(*match);
      ++num_matched_between_;
    }
  }
  scans_.push_back({utime, static_cast<int>(steps_.size()) - 1, T_step_base});
  result.status = step ? mapping::ScanStatus::kInserted
                       : (has_points ? mapping::ScanStatus::kMotionFiltered : mapping::ScanStatus::kNoValidPoints);
  if (auto pose = poseAt(utime)) result.T_map_base = result.T_local_base = *pose;
  return result;
}

const std::vector<Pose2>& RbpfMapper::bestPath() const {
  if (best_path_steps_ == static_cast<int>(steps_.size())) return best_path_;
  best_path_.assign(steps_.size(), Pose2());
  if (filter_.initialized()) {
    for (const TrajectoryNode* node = filter_.particles()[static_cast<size_t>(filter_.bestIndex())].node.get();
         node != nullptr; node = node->parent.get()) {
      if (node->step < static_cast<int>(best_path_.size())) best_path_[static_cast<size_t>(node->step)] = node->pose;
    }
  }
  best_path_steps_ = static_cast<int>(steps_.size());
  return best_path_;
}

std::vector<mapping::TrajectoryPoint> RbpfMapper::trajectory() const {
  const std::vector<Pose2>& path = bestPath();
  std::vector<mapping::TrajectoryPoint> out;
  out.reserve(path.size());
  for (size_t i = 0; i < path.size(); ++i) out.push_back({steps_[i].utime, path[i]});
  return out;
}

std::optional<Pose2> RbpfMapper::poseAt(Utime utime) const {
  if (steps_.empty() || scans_.empty()) return std::nullopt;
  auto it = std::upper_bound(scans_.begin(), scans_.end(), utime,
                             [](Utime t, const ScanRecord& scan) { return t < scan.utime; });
  if (it == scans_.begin()) return std::nullopt;
  const ScanRecord& scan = *(it - 1);
  if (scan.step < 0) return std::nullopt;
  return bestPath()[static_cast<size_t>(scan.step)] * scan.T_step_base;
}

mapping::OccupancyGrid RbpfMapper::occupancyGrid() const {
  if (!filter_.initialized()) return {};
  return filter_.particles()[static_cast<size_t>(filter_.bestIndex())].map.toOccupancyGrid();
}

mapping::MapperStatus RbpfMapper::status() const {
  mapping::MapperStatus s;
  s.num_scans = static_cast<int>(scans_.size()) + num_dropped_scans_;
  s.num_dropped_scans = num_dropped_scans_;
  s.num_nodes = static_cast<int>(steps_.size());
  s.particle_filter = mapping::MapperStatus::ParticleFilter{static_cast<int>(filter_.particles().size()),
                                                            filter_.numSteps(), filter_.numResamples(), last_neff_};
  return s;
}

RbpfStatus RbpfMapper::rbpfStatus(bool with_map_memory) const {
  RbpfStatus s;
  s.num_particles = static_cast<int>(filter_.particles().size());
  s.num_steps = filter_.numSteps();
  s.num_resamples = filter_.numResamples();
  s.num_fallbacks = num_fallbacks_;
  s.num_matched = num_matched_;
  s.num_tracked = num_tracked_;
  s.num_matched_between_steps = num_matched_between_;
  s.num_line_refined_between_steps = num_line_refined_;
  s.num_line_refined_draws = filter_.numLineRefined();
  s.num_reversed_odometry = num_reversed_;
  s.num_constant_velocity = num_constant_velocity_;
  s.effective_sample_size = last_neff_;
  if (!with_map_memory) return s;
  std::unordered_set<const CowGrid::Tile*> tiles;
  for (const Particle& particle : filter_.particles()) particle.map.collectTiles(&tiles);
  s.num_tiles = static_cast<int>(tiles.size());
  s.map_memory_mb = static_cast<double>(tiles.size() * sizeof(CowGrid::Tile)) / (1024.0 * 1024.0);
  return s;
}

}  // namespace cairn::particle_slam
