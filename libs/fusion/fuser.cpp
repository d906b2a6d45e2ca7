#include "fusion/fuser.h"

#include <algorithm>
#include <cmath>

#include "fusion/filter_factory.h"

namespace cairn::fusion {
namespace {

const char* const kFirstInput = "first input";  // starting is not a reset

}  // namespace

const char* inputName(Input input) {
  static const char* const kNames[kInputCount] = {"odom", "imu", "gps", "pose"};
  return kNames[static_cast<int>(input)];
}

Fuser::Fuser(FusionOptions options) : options_(std::move(options)) {}
Fuser::~Fuser() = default;

const char* Fuser::filterName() const { return options_.filter.type.c_str(); }

const InputOptions& Fuser::optionsOf(Input input) const {
  switch (input) {
    case Input::kOdom: return options_.odom;
    case Input::kImu: return options_.imu;
    case Input::kGps: return options_.gps;
    case Input::kPose: break;
  }
  return options_.pose;
}

Outcome Fuser::process(Input input, const Observation& observation) {
  const InputOptions& options = optionsOf(input);
  std::string reason;
  const auto m = prepareMeasurement(observation, options, input == Input::kImu, &reason);
  if (!m) {
    reject(input, reason);
    return Outcome::kRejectedInvalid;
  }
  InputStats& stats = stats_[static_cast<size_t>(input)];
  ++stats.received;
  const Utime t = observation.utime;
  const double dt = utimeToSeconds(t - time_);
  if (!filter_) {
    reset(t, kFirstInput, false);
  } else if (dt < -options_.clock_jump_reset_s) {
    reset(t, "the clock jumped back " + std::to_string(-dt) + " s", false);
  } else if (dt > options_.max_gap_s) {
    reset(t, "no input for " + std::to_string(dt) + " s", true);
  }
  double nis = 0.0;
  Outcome outcome;
  if (t >= time_) {
    outcome = fuseAt(input, *m, t, &nis);
  } else if (utimeToSeconds(time_ - t) <= std::min(options.max_delay_s, options_.history_s)) {
    outcome = fuseLate(input, *m, t, &nis);
  } else {
    outcome = Outcome::kDroppedLate;
  }
  stats.count(outcome);
  if (outcome == Outcome::kFused) {
    stats.nis_sum += nis;
    stats.dof_sum += m->model.dimension();
    if (t < time_) ++stats.fused_late;
  }
  return outcome;
}

void Fuser::reject(Input input, const std::string& reason) {
  InputStats& stats = stats_[static_cast<size_t>(input)];
  ++stats.received;
  stats.count(Outcome::kRejectedInvalid);
  last_rejection_ = std::string(inputName(input)) + ": " + reason;
}

Outcome Fuser::fuseAt(Input input, const Measurement& m, Utime utime, double* nis) {
  Entry entry{input, m, utime, time_, filter_->clone()};
  if (!filter_->predict(utimeToSeconds(utime - time_))) {
    reset(utime, "numerical failure in prediction", true);
    return Outcome::kNumericalFailure;
  }
  time_ = utime;
  const FilterUpdate update = filter_->update(m.model, m.z, m.R, optionsOf(input).mahalanobis_threshold,
                                              static_cast<int>(input));
  history_.push_back(std::move(entry));
  prune();
  *nis = update.nis;
  if (update.numerical_failure) return Outcome::kNumericalFailure;
  return update.accepted ? Outcome::kFused : Outcome::kRejectedGate;
}

Outcome Fuser::fuseLate(Input input, const Measurement& m, Utime utime, double* nis) {
  const auto first_after =
      std::find_if(history_.begin(), history_.end(), [utime](const Entry& e) { return e.utime > utime; });
  if (first_after == history_.end() || first_after->time_before > utime) return Outcome::kDroppedLate;
  std::deque<Entry> replay(std::make_move_iterator(first_after), std::make_move_iterator(history_.end()));
  history_.erase(first_after, history_.end());
  filter_ = std::move(replay.front().before);
  time_ = replay.front().time_before;
  const Outcome outcome = fuseAt(input, m, utime, nis);
  double ignored = 0.0;
  for (const Entry& e : replay) fuseAt(e.input, e.measurement, e.utime, &ignored);
  return outcome;
}

void Fuser::prune() {
  const Utime horizon = time_ - secondsToUtime(options_.history_s);
  while (!history_.empty() && history_.front().utime < horizon) history_.pop_front();
}

void Fuser::reset(Utime utime, const std::string& reason, bool keep_pose) {
  std::unique_ptr<Filter> fresh = makeFilter(options_.filter);
  if (keep_pose && filter_) {
    Eigen::VectorXd x = fresh->state();
    Eigen::MatrixXd P = fresh->covariance();
    for (int i : {kX, kY, kYaw, kGyroBias}) x(i) = filter_->state()(i);
    P.topLeftCorner(3, 3) = filter_->covariance().topLeftCorner(3, 3);
    fresh->reset(x, P);
  }
  filter_ = std::move(fresh);
  time_ = utime;
  history_.clear();
  if (reason != kFirstInput) {
    ++resets_;
    last_reset_ = reason;
  }
}

std::optional<Estimate> Fuser::estimateAt(Utime utime) const {
  if (!filter_) return std::nullopt;
  Estimate estimate;
  estimate.utime = std::max(utime, time_);
  const double dt = utimeToSeconds(estimate.utime - time_);
  std::unique_ptr<Filter> ahead = filter_->clone();
  if (dt > 0.0 && dt <= options_.max_gap_s) ahead->predict(dt);
  if (dt > options_.max_gap_s) estimate.utime = time_;  // no extrapolation over a silence
  estimate.x = ahead->state();
  estimate.P = ahead->covariance();
  return estimate;
}

}  // namespace cairn::fusion
