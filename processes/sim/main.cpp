// cairn-sim: the embedded robot world. Live, it publishes sensors in real time (or
// --speed times faster) and follows CMD_VEL, falling back to its scripted route; with
// --duration SECONDS -o OUT.lcmlog it writes a log as fast as the CPU allows.

#include <memory>

#include "bus/runtime.h"
#include "cairn/twist_command_t.hpp"
#include "sim/simulator.h"
#include "sim_publisher.h"

// What --help says.
const cairn::bus::ProcessInfo kInfo{
    "sim", "the embedded robot world: its sensors in real time (or --speed times faster), following CMD_VEL",
    {"CMD_VEL"},
    {"LIDAR_SCAN", "ODOM_WHEEL", "WHEEL_TICKS", "IMU", "GPS", "SONAR", "GROUND_TRUTH"},
    cairn::bus::kReplaysLog | cairn::bus::kGenerates};

int main(int argc, char** argv) {
  double speed = 1.0;
  return cairn::bus::runProcess(
      argc, argv, kInfo,
      [&speed](cairn::bus::Runtime& rt) {
        const auto options = rt.loadOptions<cairn::sim::SimOptions>();
        std::shared_ptr<const cairn::sim::World> world;
        try {
          world = cairn::sim::loadWorld(options.world);
        } catch (const std::runtime_error& e) {
          throw cairn::options::Error(rt.flags().config_path + ": world: " + e.what());
        }
        auto publisher = std::make_shared<cairn::sim::SimPublisher>(rt.bus());
        auto sim = std::make_shared<std::unique_ptr<cairn::sim::Simulator>>();
        auto start = std::make_shared<cairn::Utime>(0);
        // Simulation time runs `speed` times faster than bus time from the first tick.
        auto simTime = [&rt, start, speed] {
          return *start + static_cast<cairn::Utime>(static_cast<double>(rt.now() - *start) * speed);
        };
        rt.bus().subscribe<cairn::twist_command_t>("CMD_VEL", [&rt, sim, simTime](const cairn::twist_command_t& cmd) {
          if (!*sim || !(*sim)->command(simTime(), cmd.vx_mps, cmd.yaw_rate_radps)) {
            rt.bus().countDropped("CMD_VEL", "not finite, beyond twice the limits, or before the first tick");
          }
        });
        rt.every(0.01, [&rt, options, world, publisher, sim, start, simTime] {
          if (!*sim) {
            *start = rt.now();
            *sim = std::make_unique<cairn::sim::Simulator>(options, world, *start);
          }
          (*sim)->advanceTo(simTime(), *publisher);
          rt.setState(std::string((*sim)->routeDone() ? "route done" : "driving") +
                      ", collisions: " + std::to_string((*sim)->collisions()));
        });
      },
      [&speed](CLI::App& app) {
        app.add_option("--speed", speed, "live: simulated seconds per second")->check(CLI::Range(0.01, 1000.0));
      });
}
