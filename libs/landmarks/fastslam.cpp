#include "landmarks/fastslam.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "core/angles.h"
#include "landmarks/data_association.h"
#include "landmarks/pose_increment.h"
#include "particle_slam/resampling.h"

namespace cairn::landmarks {
namespace {

double logGaussian(const Eigen::Vector2d& nu, const Eigen::Matrix2d& S) {
  return -0.5 * nu.dot(S.inverse() * nu) - std::log(2.0 * kPi) - 0.5 * std::log(S.determinant());
}

// The log-likelihood an observation left without a landmark is given: the density at the
// new-landmark distance of a landmark known as well as the sensor measures.
double logNewLandmark(const LandmarkObservation& o, const AssociationOptions& options) {
  return -0.5 * options.new_landmark_chi2 - std::log(2.0 * kPi) - 0.5 * std::log(o.covariance().determinant());
}

}  // namespace

FastSlam::FastSlam(const LandmarkSlamOptions& options, const Pose2& T_map_base)
    : options_(options),
      motion_(options.motion),
      particles_(static_cast<size_t>(options.fastslam.particles)),
      rng_(static_cast<uint64_t>(options.fastslam.seed)) {
  for (auto& p : particles_) p.pose = T_map_base;
}

void FastSlam::predict(const Pose2& odometry_increment, double dt_s) {
  pending_increment_ = pending_increment_ * odometry_increment;
  pending_dt_s_ += dt_s;
}

std::vector<Association> FastSlam::associateParticle(const LandmarkScan& scan, const Particle& particle,
                                                     const Pose2& pose, const Eigen::Matrix3d& pose_covariance) const {
  const int num_obs = static_cast<int>(scan.observations.size());
  if (options_.association.use_known_ids) {
    std::vector<int64_t> observation_ids, landmark_ids;
    for (const auto& o : scan.observations) observation_ids.push_back(o.id);
    for (const auto& l : particle.landmarks) landmark_ids.push_back(l.track.known_id);
    return associateByIds(observation_ids, landmark_ids);
  }
  std::vector<AssociationCandidate> candidates;
  for (size_t j = 0; j < particle.landmarks.size(); ++j) {
    const Landmark& l = particle.landmarks[j];
    RangeBearingJacobians H;
    const RangeBearing predicted = observe(pose, scan.T_base_sensor, l.mean, &H);
    if (!scan.covers(predicted) && predicted.range_m > 1.5 * scan.max_range_m) continue;
    const Eigen::Matrix2d HPHt = H.H_landmark * l.covariance * H.H_landmark.transpose() +
                                 H.H_pose * pose_covariance * H.H_pose.transpose();
    for (int i = 0; i < num_obs; ++i) {
      const LandmarkObservation& o = scan.observations[static_cast<size_t>(i)];
      const Eigen::Vector2d nu = innovation(o.z, predicted);
      candidates.push_back({i, static_cast<int>(j), nu.dot((HPHt + o.covariance()).inverse() * nu)});
    }
  }
  return associate(num_obs, std::move(candidates), options_.association);
}

Pose2 FastSlam::drawPose(const LandmarkScan& scan, const Particle& particle,
                         const std::vector<Association>& associations, const Pose2& mean,
                         const Eigen::Matrix3d& covariance) {
  Eigen::Vector3d mu = mean.vector();
  Eigen::Matrix3d sigma = covariance;
  if (options_.fastslam.proposal == "observations") {
    for (size_t i = 0; i < associations.size(); ++i) {
      if (associations[i].kind != AssociationKind::kLandmark) continue;
      const Landmark& l = particle.landmarks[static_cast<size_t>(associations[i].landmark)];
      const LandmarkObservation& o = scan.observations[i];
      RangeBearingJacobians H;
      const RangeBearing predicted = observe(Pose2(mu.x(), mu.y(), mu.z()), scan.T_base_sensor, l.mean, &H);
      const Eigen::Matrix2d S = H.H_pose * sigma * H.H_pose.transpose() +
                                H.H_landmark * l.covariance * H.H_landmark.transpose() + o.covariance();
      const Eigen::Matrix<double, 3, 2> K = sigma * H.H_pose.transpose() * S.inverse();
      mu += K * innovation(o.z, predicted);
      sigma = (Eigen::Matrix3d::Identity() - K * H.H_pose) * sigma;
      sigma = 0.5 * (sigma + sigma.transpose()).eval();
    }
  }
  const Eigen::LLT<Eigen::Matrix3d> llt(sigma);
  std::normal_distribution<double> normal(0.0, 1.0);
  const Eigen::Vector3d e(normal(rng_), normal(rng_), normal(rng_));
  const Eigen::Vector3d sample = llt.info() == Eigen::Success ? Eigen::Vector3d(mu + llt.matrixL() * e) : mu;
  return Pose2(sample.x(), sample.y(), sample.z());
}

UpdateSummary FastSlam::updateParticle(const LandmarkScan& scan, Particle* particle) {
  UpdateSummary summary;
  summary.observations = static_cast<int>(scan.observations.size());
  // The prior of the new pose: the odometry increment with the motion model's noise.
  const Pose2 u = motion_.meanIncrement(pending_increment_, pending_dt_s_);
  const IncrementJacobians J = composeIncrement(particle->pose, u);
  const Eigen::Matrix3d Q = J.W * Eigen::Matrix3d(motion_.sigmas(u).cwiseAbs2().asDiagonal()) * J.W.transpose();
  const Pose2 predicted_pose(J.pose.x(), J.pose.y(), J.pose.yaw());
  std::vector<Association> associations;
  if (options_.fastslam.proposal == "observations") {
    associations = associateParticle(scan, *particle, predicted_pose, Q);
    particle->pose = drawPose(scan, *particle, associations, predicted_pose, Q);
  } else {
    particle->pose = drawPose(scan, *particle, {}, predicted_pose, Q);
    associations = associateParticle(scan, *particle, particle->pose, Eigen::Matrix3d::Zero());
  }
  // FastSLAM 2.0 weighs by the likelihood at the prior (marginal over the proposal), 1.0 at the drawn pose.
  const bool from_observations = options_.fastslam.proposal == "observations";
  const Eigen::Matrix3d weight_pose_covariance = from_observations ? Q : Eigen::Matrix3d::Zero();
  const Pose2 weight_pose = from_observations ? predicted_pose : particle->pose;
  std::vector<bool> seen(particle->landmarks.size(), false);
  for (size_t i = 0; i < associations.size(); ++i) {
    const LandmarkObservation& o = scan.observations[i];
    if (associations[i].kind != AssociationKind::kLandmark) {
      particle->log_weight += logNewLandmark(o, options_.association);
      continue;
    }
    const size_t j = static_cast<size_t>(associations[i].landmark);
    Landmark& l = particle->landmarks[j];
    RangeBearingJacobians H0;
    const RangeBearing at_prior = observe(weight_pose, scan.T_base_sensor, l.mean, &H0);
    const Eigen::Matrix2d L = H0.H_pose * weight_pose_covariance * H0.H_pose.transpose() +
                              H0.H_landmark * l.covariance * H0.H_landmark.transpose() + o.covariance();
    particle->log_weight += logGaussian(innovation(o.z, at_prior), L);
    // The landmark's EKF, from the drawn pose.
    RangeBearingJacobians H;
    const RangeBearing predicted = observe(particle->pose, scan.T_base_sensor, l.mean, &H);
    const Eigen::Matrix2d S = H.H_landmark * l.covariance * H.H_landmark.transpose() + o.covariance();
    const Eigen::Matrix2d K = l.covariance * H.H_landmark.transpose() * S.inverse();
    l.mean += K * innovation(o.z, predicted);
    l.covariance = (Eigen::Matrix2d::Identity() - K * H.H_landmark) * l.covariance;
    l.covariance = 0.5 * (l.covariance + l.covariance.transpose()).eval();
    l.track.seen(o.id, &summary);
    seen[j] = true;
    ++summary.associated;
  }
  std::vector<Landmark> kept;
  kept.reserve(particle->landmarks.size());
  for (size_t j = 0; j < particle->landmarks.size(); ++j) {
    Landmark& l = particle->landmarks[j];
    if (!seen[j] && scan.covers(observe(particle->pose, scan.T_base_sensor, l.mean))) l.track.missed();
    if (l.track.prune(options_.pruning)) {
      ++summary.pruned;
      continue;
    }
    kept.push_back(std::move(l));
  }
  particle->landmarks = std::move(kept);
  for (size_t i = 0; i < associations.size(); ++i) {
    const LandmarkObservation& o = scan.observations[i];
    if (associations[i].kind == AssociationKind::kAmbiguous) ++summary.ambiguous;
    if (associations[i].kind != AssociationKind::kNew) continue;
    for (const auto& l : particle->landmarks) summary.duplicates += (o.id >= 0 && l.track.known_id == o.id) ? 1 : 0;
    InverseJacobians G;
    Landmark l;
    l.mean = landmarkFrom(particle->pose, scan.T_base_sensor, o.z, &G);
    l.covariance = G.G_observation * o.covariance() * G.G_observation.transpose();
    l.track.id = particle->next_id++;
    l.track.known_id = o.id;
    particle->landmarks.push_back(std::move(l));
    ++summary.created;
  }
  return summary;
}

UpdateSummary FastSlam::update(const LandmarkScan& scan) {
  UpdateSummary summary;
  for (size_t k = 0; k < particles_.size(); ++k) {
    const UpdateSummary s = updateParticle(scan, &particles_[k]);
    if (k == best_) summary = s;  // the counts of the particle whose map is reported
  }
  pending_increment_ = Pose2();
  pending_dt_s_ = 0.0;
  normalizeAndResample();
  return summary;
}

std::vector<double> FastSlam::weights() const {
  double top = -std::numeric_limits<double>::infinity();
  for (const auto& p : particles_) top = std::max(top, p.log_weight);
  std::vector<double> w;
  double sum = 0.0;
  for (const auto& p : particles_) {
    w.push_back(std::exp(p.log_weight - top));
    sum += w.back();
  }
  for (double& v : w) v /= sum;
  return w;
}

double FastSlam::effectiveSampleSize() const { return particle_slam::effectiveSampleSize(weights()); }

void FastSlam::normalizeAndResample() {
  const std::vector<double> w = weights();
  best_ = static_cast<size_t>(std::max_element(w.begin(), w.end()) - w.begin());
  for (size_t k = 0; k < particles_.size(); ++k) particles_[k].log_weight = std::log(std::max(w[k], 1e-300));
  if (particle_slam::effectiveSampleSize(w) >= options_.fastslam.resample_threshold * static_cast<double>(w.size())) {
    return;
  }
  const std::vector<int> parents = particle_slam::lowVarianceResample(w, rng_);
  std::vector<Particle> next;
  next.reserve(parents.size());
  for (int parent : parents) {
    next.push_back(particles_[static_cast<size_t>(parent)]);
    next.back().log_weight = 0.0;
  }
  particles_ = std::move(next);
  // The heaviest particle has weight >= 1/N, so low-variance resampling keeps it.
  const auto kept = std::find(parents.begin(), parents.end(), static_cast<int>(best_));
  best_ = kept == parents.end() ? 0 : static_cast<size_t>(kept - parents.begin());
  ++resamplings_;
}

Pose2 FastSlam::pose() const {
  const std::vector<double> w = weights();
  Eigen::Vector2d t = Eigen::Vector2d::Zero();
  double c = 0.0, s = 0.0;
  for (size_t k = 0; k < particles_.size(); ++k) {
    const Pose2 p = particles_[k].pose * pending_increment_;
    t += w[k] * p.translation();
    c += w[k] * std::cos(p.yaw());
    s += w[k] * std::sin(p.yaw());
  }
  return Pose2(t, std::atan2(s, c));
}

Eigen::Matrix3d FastSlam::poseCovariance() const {
  const std::vector<double> w = weights();
  const Pose2 mean = pose();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (size_t k = 0; k < particles_.size(); ++k) {
    const Pose2 p = particles_[k].pose * pending_increment_;
    const Eigen::Vector3d d(p.x() - mean.x(), p.y() - mean.y(), angleDiff(p.yaw(), mean.yaw()));
    covariance += w[k] * d * d.transpose();
  }
  return covariance;
}

std::vector<LandmarkEstimate> FastSlam::landmarks() const {
  std::vector<LandmarkEstimate> out;
  for (const auto& l : particles_[best_].landmarks) {
    out.push_back({l.track.id, l.track.known_id, l.mean, l.covariance, l.track.observations});
  }
  return out;
}

}  // namespace cairn::landmarks
