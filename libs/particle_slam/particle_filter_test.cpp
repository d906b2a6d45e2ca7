#include "particle_slam/particle_filter.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"
#include "mapping/testing_world.h"
#include "testing/catch.h"

namespace cairn::particle_slam {
namespace {

namespace mt = mapping::testing;

struct Spread {
  double mean_error_m = 0.0;  // of the particle positions from the truth
  double mean_yaw_error_rad = 0.0;
  double std_m = 0.0;         // of the particle positions about their mean
  double median_error_m = 0.0;
};

Spread spreadAround(const std::vector<Particle>& particles, const Pose2& truth) {
  Spread s;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Particle& p : particles) {
    s.mean_error_m += (p.pose.translation() - truth.translation()).norm() / particles.size();
    s.mean_yaw_error_rad += std::abs(angleDiff(p.pose.yaw(), truth.yaw())) / particles.size();
    mean += p.pose.translation() / particles.size();
  }
  for (const Particle& p : particles) s.std_m += (p.pose.translation() - mean).squaredNorm() / particles.size();
  s.std_m = std::sqrt(s.std_m);
  std::vector<double> errors;
  for (const Particle& p : particles) errors.push_back((p.pose.translation() - truth.translation()).norm());
  std::sort(errors.begin(), errors.end());
  s.median_error_m = errors[errors.size() / 2];
  return s;
}

// One step in the room from a map of the first scan, odometry off by 8 cm and 2 degrees.
Spread oneStep(ParticleFilterOptions options) {
  const mt::World room = mt::makeRoom();
  const mt::LidarModel lidar{360, 20.0};
  const Pose2 start(-1.0, -1.0, 0.2);
  const Pose2 truth = start * Pose2(0.6, 0.0, 0.1);
  ParticleFilter filter(options);
  filter.initialize(start, mt::simulateScan(room, start, lidar));
  const Pose2 odometry_increment(0.6 + 0.08, 0.03, 0.1 - degToRad(2.0));
  filter.update(odometry_increment, 1.0, mt::simulateScan(room, truth, lidar));
  REQUIRE(static_cast<int>(filter.particles().size()) == options.num_particles);
  return spreadAround(filter.particles(), truth);
}

}  // namespace

TEST_CASE("the improved proposal concentrates particles around the true pose, the motion model alone does not") {
  ParticleFilterOptions options;
  options.num_particles = 30;
  options.resample_threshold = 0.0;  // the proposal alone
  const Spread improved = oneStep(options);
  // Matches start from motion-model draws (7 cm spread); GMapping's flat sigma stops them
  // within a few cm of the truth.
  CHECK(improved.median_error_m < 0.035);
  CHECK(improved.mean_yaw_error_rad < degToRad(0.5));
  options.minimum_score = 1e9;  // every match rejected: sample the motion model
  const Spread motion = oneStep(options);
  CHECK(motion.median_error_m > 0.08);
  CHECK(motion.median_error_m > 3.0 * improved.median_error_m);
  CHECK(motion.mean_error_m > 2.0 * improved.mean_error_m);
  // A sharper score puts most particles within a centimetre.
  options.minimum_score = 0.0;
  options.scan_matcher.sigma = 0.01;
  CHECK(oneStep(options).median_error_m < 0.01);
}

TEST_CASE("the proposal with point-to-line refinement puts the particles within a few mm, still apart") {
  ParticleFilterOptions options;
  options.num_particles = 30;
  options.resample_threshold = 0.0;
  const Spread flat = oneStep(options);
  options.proposal.refine_lines.iterations = 10;
  const Spread refined = oneStep(options);
  INFO("median error flat " << flat.median_error_m << " m, refined " << refined.median_error_m << " m (spread "
                            << refined.std_m << " m)");
  CHECK(refined.median_error_m < 0.01);
  CHECK(refined.median_error_m < 0.5 * flat.median_error_m);
  CHECK(refined.mean_yaw_error_rad < degToRad(0.2));
  // The Gaussian draw around each refined match keeps the particles apart.
  CHECK(refined.std_m > 1e-4);
}

TEST_CASE("a match from the tracked increment recovers a turn the odometry under-reports by 0.6 rad") {
  const mt::World room = mt::makeRoom();
  const mt::LidarModel lidar{360, 20.0};
  const Pose2 start(-1.0, -1.0, 0.2);
  const Pose2 truth_increment(0.5, 0.1, 0.6);
  const Pose2 truth = start * truth_increment;
  // The wheels report no turn (0.6 rad short); the scans between steps tracked it to ~1 cm.
  const Pose2 odometry_increment(0.5, 0.1, 0.0);
  const Pose2 tracked_increment = truth_increment * Pose2(0.01, -0.01, 0.005);
  auto step = [&](bool tracked_start, bool give_tracked) {
    ParticleFilterOptions options;
    options.num_particles = 30;
    options.resample_threshold = 0.0;
    options.proposal.tracked_start = tracked_start;
    ParticleFilter filter(options);
    filter.initialize(start, mt::simulateScan(room, start, lidar));
    const StepStats stats = filter.update(odometry_increment, 1.0, mt::simulateScan(room, truth, lidar),
                                          give_tracked ? std::optional<Pose2>(tracked_increment) : std::nullopt);
    return std::make_pair(spreadAround(filter.particles(), truth), stats.num_tracked);
  };
  const auto [from_odometry, none] = step(true, false);
  CHECK(none == 0);
  CHECK(from_odometry.median_error_m > 0.06);
  const auto [off, none_either] = step(false, true);  // the option off: the tracked increment is ignored
  CHECK(none_either == 0);
  CHECK(off.median_error_m == from_odometry.median_error_m);
  const auto [from_tracked, num_tracked] = step(true, true);
  CHECK(num_tracked > 15);
  CHECK(from_tracked.median_error_m < 0.035);
  CHECK(from_odometry.median_error_m > 3.0 * from_tracked.median_error_m);
  CHECK(from_tracked.mean_yaw_error_rad < degToRad(0.5));
}

TEST_CASE("resampling in the filter keeps N particles and copies share maps without leaking writes") {
  const mt::World room = mt::makeRoom();
  const mt::LidarModel lidar{360, 20.0};
  ParticleFilterOptions options;
  options.num_particles = 20;
  options.resample_threshold = 1.0;  // resample at every step
  options.minimum_score = 1e9;       // motion model: particles differ, weights differ
  ParticleFilter filter(options);
  Pose2 truth(-1.0, -1.0, 0.2);
  filter.initialize(truth, mt::simulateScan(room, truth, lidar));
  truth = truth * Pose2(0.3, 0.0, 0.05);
  const StepStats stats = filter.update(Pose2(0.3, 0.0, 0.05), 1.0, mt::simulateScan(room, truth, lidar));
  CHECK(stats.resampled);
  CHECK(stats.effective_sample_size < 20.0);
  auto& particles = filter.mutableParticles();
  REQUIRE(particles.size() == 20u);
  // Low variance keeps parents in order: some neighbours are copies of one parent.
  int copies = 0;
  for (size_t i = 1; i < particles.size(); ++i) copies += particles[i].node == particles[i - 1].node;
  REQUIRE(copies > 0);
  for (size_t k = 0; k < particles.size(); ++k) {
    CHECK(particles[k].log_weight == 0.0);
    // Copies of one parent share every tile.
    if (k > 0 && particles[k].node == particles[k - 1].node) CHECK(particles[k].map.numExclusiveTiles() == 0);
  }
  // Writing into one particle's map changes no other particle's.
  size_t i = 1;
  while (particles[i].node != particles[i - 1].node) ++i;
  const Eigen::Array2i c = particles[i].map.cellIndex(truth.translation());
  const Cell before = particles[i - 1].map.cell(c.x(), c.y());
  CHECK(particles[i].map.tileAt(c.x(), c.y()) == particles[i - 1].map.tileAt(c.x(), c.y()));
  particles[i].map.mutableCell(c.x(), c.y()).hits = 1234;
  CHECK(particles[i].map.cell(c.x(), c.y()).hits == 1234);
  for (size_t j = 0; j < particles.size(); ++j) {
    if (j == i) continue;
    CHECK(particles[j].map.cell(c.x(), c.y()).hits != 1234);
  }
  CHECK(particles[i - 1].map.cell(c.x(), c.y()).hits == before.hits);
  CHECK(particles[i - 1].map.cell(c.x(), c.y()).visits == before.visits);
}

TEST_CASE("the filter is deterministic for one seed") {
  ParticleFilterOptions options;
  options.num_particles = 5;
  options.minimum_score = 1e9;
  const Spread a = oneStep(options);
  const Spread b = oneStep(options);
  CHECK(a.mean_error_m == b.mean_error_m);
  options.seed = 2;
  const Spread c = oneStep(options);
  CHECK(a.mean_error_m != c.mean_error_m);
}

TEST_CASE("particle filter options built in code with an out-of-range value get options::Error") {
  ParticleFilterOptions options;
  options.num_particles = 0;
  CHECK_THROWS_MATCHES(ParticleFilter(options), options::Error,
                       Catch::Matchers::Message("particle filter options: num_particles: value 0 is out of range [1, 100000]"));
}

}  // namespace cairn::particle_slam
