// cairn-device-emulator: the robot's serial devices on pseudo-terminals, fed by the
// embedded simulator in real time, so the drivers can run without hardware. Each
// device's pty is linked at <link_dir>/<device>; SIGUSR1 unplugs them all for
// unplug_s. What each device sent is also published on EMU_<CHANNEL> for tests, and
// the simulator's GROUND_TRUTH for evaluation.
//   cairn-device-emulator --config configs/drivers/emulator.yaml [--link-dir DIR] [--devices lidar,base]

#include <csignal>
#include <filesystem>
#include <memory>

#include <spdlog/spdlog.h>

#include "base_emulator.h"
#include "bus/msg_conversion.h"
#include "bus/runtime.h"
#include "emulator_options.h"
#include "gps_emulator.h"
#include "imu_emulator.h"
#include "lidar_emulator.h"
#include "sim/simulator.h"

namespace {

volatile std::sig_atomic_t g_unplug = 0;
void onUsr1(int) { g_unplug = 1; }

using Devices = std::vector<std::unique_ptr<cairn::drivers::EmulatedDevice>>;

// Hands every simulator output to the devices, with the wall time it is delivered at.
class DeviceSink : public cairn::sim::SensorSink {
 public:
  DeviceSink(Devices& devices, cairn::bus::Runtime& rt) : devices_(devices), rt_(rt) {}
  void onScan(const cairn::LaserScan& s) override { each([&](auto& d) { d.onScan(s, rt_.now()); }); }
  void onTicks(const cairn::sim::WheelTicks& t) override { each([&](auto& d) { d.onTicks(t, rt_.now()); }); }
  void onOdometry(const cairn::sim::WheelOdometrySample&) override {}
  void onImu(const cairn::sim::ImuSample& i) override { each([&](auto& d) { d.onImu(i, rt_.now()); }); }
  void onGps(const cairn::sim::GpsFix& g) override { each([&](auto& d) { d.onGps(g, rt_.now()); }); }
  // For evaluation only, as cairn-sim publishes it; no driver sees it.
  void onGroundTruth(const cairn::sim::GroundTruth& t) override {
    rt_.bus().publish("GROUND_TRUTH", cairn::bus::toStampedMsg(rt_.now(), "world", "base_link", t.T_world_base));
  }

 private:
  template <class F> void each(F f) {
    for (auto& d : devices_) f(*d);
  }
  Devices& devices_;
  cairn::bus::Runtime& rt_;
};

}  // namespace

// What --help says.
const cairn::bus::ProcessInfo kInfo{
    "device-emulator", "the robot's serial devices on pseudo-terminals, fed by the simulator in real time",
    {},
    {"EMU_LIDAR_SCAN", "EMU_WHEEL_TICKS", "EMU_IMU", "EMU_GPS", "GROUND_TRUTH"},
    cairn::bus::kLiveOnly};

int main(int argc, char** argv) {
  using namespace cairn;
  std::string link_dir;
  std::vector<std::string> only;
  return bus::runProcess(
      argc, argv, kInfo,
      [&link_dir, &only](bus::Runtime& rt) {
        auto options = rt.loadOptions<drivers::EmulatorOptions>();
        if (!link_dir.empty()) options.link_dir = link_dir;
        if (!only.empty()) options.devices = only;
        const auto sim_options = options::loadFile<sim::SimOptions>(options.sim_config);
        std::shared_ptr<const sim::World> world;
        try {
          world = sim::loadWorld(sim_options.world);
        } catch (const std::runtime_error& e) {
          throw options::Error(options.sim_config + ": world: " + e.what());
        }
        std::filesystem::create_directories(options.link_dir);
        auto simulator = std::make_shared<sim::Simulator>(sim_options, world, rt.now());
        auto devices = std::make_shared<Devices>();
        for (const auto& name : options.devices) {
          const std::string link = options.link_dir + "/" + name;
          if (name == "lidar") {
            devices->push_back(std::make_unique<drivers::LidarEmulator>(link, options.lidar, options.faults, rt.bus()));
          } else if (name == "base") {
            devices->push_back(std::make_unique<drivers::BaseEmulator>(
                link, options.base, sim_options.robot.track_width_m, sim_options.robot.ticks_per_revolution,
                static_cast<int>(sim_options.encoder_rate_hz), options.faults, rt.bus(), *simulator));
          } else if (name == "imu") {
            devices->push_back(std::make_unique<drivers::ImuEmulator>(link, options.faults, rt.bus()));
          } else {
            devices->push_back(std::make_unique<drivers::GpsEmulator>(link, options.gps, options.faults, rt.bus()));
          }
          devices->back()->plug();
        }
        std::signal(SIGUSR1, onUsr1);
        auto sink = std::make_shared<DeviceSink>(*devices, rt);
        rt.every(0.002, [&rt, options, simulator, devices, sink] {
          const Utime now = rt.now();
          if (g_unplug) {
            g_unplug = 0;
            for (auto& d : *devices) d->unplug(now, options.unplug_s);
          }
          simulator->advanceTo(now, *sink);
          for (auto& d : *devices) d->poll(now);
        });
        rt.every(0.5, [&rt, devices] {
          std::string state = "emulating";
          for (const auto& d : *devices) state += " " + d->name() + " (" + std::to_string(d->faultsInjected()) + " faults)";
          rt.setState(state);
        });
        rt.onShutdown([devices] { devices->clear(); });  // closes the ptys, removes the links
      },
      [&link_dir, &only](CLI::App& app) {
        app.add_option("--link-dir", link_dir, "directory for the device links (overrides link_dir)");
        app.add_option("--devices", only, "devices to emulate (overrides devices)")->delimiter(',');
      });
}
