// Simulator speed: a 10-minute drive (360-beam lidar at 10 Hz, IMU at 200 Hz, encoders
// at 50 Hz) generated in-process on one thread, compared with real time; and ray
// casting through the world's grid compared with brute force over every wall, in the
// same run.
//   build/bin/cairn-bench-sim [--config configs/sim/bench.yaml] [--json build/bench/sim.json]

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/angles.h"
#include "sim/simulator.h"

namespace {

using Clock = std::chrono::steady_clock;

struct CountingSink : cairn::sim::SensorSink {
  long scans = 0, beams = 0, ticks = 0, odometry = 0, imu = 0, gps = 0, truth = 0;
  void onScan(const cairn::LaserScan& s) override {
    ++scans;
    beams += static_cast<long>(s.size());
  }
  void onTicks(const cairn::sim::WheelTicks&) override { ++ticks; }
  void onOdometry(const cairn::sim::WheelOdometrySample&) override { ++odometry; }
  void onImu(const cairn::sim::ImuSample&) override { ++imu; }
  void onGps(const cairn::sim::GpsFix&) override { ++gps; }
  void onGroundTruth(const cairn::sim::GroundTruth&) override { ++truth; }
};

double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

// Casts n random rays from random free points; returns rays per second and a checksum.
std::pair<double, double> castRays(const cairn::sim::World& world, int n) {
  std::mt19937 rng(1);
  const auto [lo, hi] = world.bounds();
  std::uniform_real_distribution<double> x(lo.x(), hi.x()), y(lo.y(), hi.y()), a(-cairn::kPi, cairn::kPi);
  double checksum = 0;
  const auto start = Clock::now();
  for (int i = 0; i < n; ++i) {
    const double angle = a(rng);
    checksum += world.raycast({x(rng), y(rng)}, {std::cos(angle), std::sin(angle)}, 12.0).value_or(0.0);
  }
  return {n / seconds(start), checksum};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cairn simulator benchmark"};
  std::string config = "configs/sim/bench.yaml";
  std::string json_path = "build/bench/sim.json";
  double duration_s = 600.0;
  app.add_option("--config", config)->check(CLI::ExistingFile);
  app.add_option("--json", json_path);
  app.add_option("--duration", duration_s)->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  const auto options = cairn::options::loadFile<cairn::sim::SimOptions>(config);
  const auto world = cairn::sim::loadWorld(options.world);
  const cairn::Utime start_utime = 1'700'000'000'000'000;

  cairn::sim::Simulator sim(options, world, start_utime);
  CountingSink sink;
  const auto t0 = Clock::now();
  sim.advanceTo(start_utime + cairn::secondsToUtime(duration_s), sink);
  const double generate_s = seconds(t0);

  const auto* segments = dynamic_cast<const cairn::sim::SegmentWorld*>(world.get());
  if (!segments) {
    std::cerr << "the ray-casting comparison needs a segment world\n";
    return 1;
  }
  const cairn::sim::SegmentWorld brute(segments->segments(), 1e4);  // one cell holds every wall
  const auto [grid_rate, grid_sum] = castRays(*world, 400'000);
  const auto [brute_rate, brute_sum] = castRays(brute, 400'000);
  const bool agree = std::abs(grid_sum - brute_sum) < 1e-6 * std::max(1.0, std::abs(brute_sum));

  std::printf("| measure | value |\n|---|---|\n");
  std::printf("| simulated time | %.0f s |\n", duration_s);
  std::printf("| outputs | %ld scans (%ld beams), %ld IMU, %ld ticks, %ld ground truth |\n", sink.scans, sink.beams,
              sink.imu, sink.ticks, sink.truth);
  std::printf("| generation wall time (one thread) | %.2f s |\n", generate_s);
  std::printf("| faster than real time | %.0fx |\n", duration_s / generate_s);
  std::printf("| ray casts/s, grid (%zu walls) | %.2e |\n", segments->segments().size(), grid_rate);
  std::printf("| ray casts/s, brute force | %.2e |\n", brute_rate);
  std::printf("| grid speed-up | %.1fx (results agree: %s) |\n", grid_rate / brute_rate, agree ? "yes" : "NO");

  nlohmann::json json = {{"simulated_s", duration_s},
                         {"generation_wall_s", generate_s},
                         {"real_time_factor", duration_s / generate_s},
                         {"scans", sink.scans},
                         {"imu", sink.imu},
                         {"ticks", sink.ticks},
                         {"raycasts_per_s_grid", grid_rate},
                         {"raycasts_per_s_brute", brute_rate},
                         {"grid_speedup", grid_rate / brute_rate},
                         {"grid_agrees_with_brute", agree}};
  std::filesystem::create_directories(std::filesystem::path(json_path).parent_path());
  std::ofstream(json_path) << json.dump(2) << "\n";
  return agree ? 0 : 1;
}
