#include "driver_rig.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <thread>

namespace cairn::testing {
namespace {

std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = 0; (at = text.find(from, at)) != std::string::npos; at += to.size()) text.replace(at, from.size(), to);
  return text;
}

std::string urlFor(const std::string& name) {
  return "udpm://239.255.76.67:" + std::to_string(20000 + (getpid() + 41 + static_cast<int>(name.size())) % 20000) +
         "?ttl=0";
}

}  // namespace

DriverRig::DriverRig(const std::string& name)
    : dir_((std::filesystem::temp_directory_path() / ("cairn_drivers_" + std::to_string(getpid()) + "_" + name)).string()),
      url_(urlFor(name)),
      bus_(url_) {
  std::filesystem::remove_all(dir_);
  std::filesystem::create_directories(dir_ + "/dev");
  bus_.subscribe<cairn::process_status_t>("STATUS_.*", [this](const cairn::process_status_t& s) {
    std::string channel = "STATUS_" + s.name;
    for (char& c : channel) c = c == '-' ? '_' : static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    statuses_[channel] = s;
  });
}

DriverRig::~DriverRig() {
  driver_.reset();
  emulator_.reset();
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

std::string DriverRig::writeConfig(const std::string& file, const std::string& yaml) {
  const std::string path = dir_ + "/" + file;
  std::ofstream(path) << replaceAll(yaml, "@SRC@", sourceDir());
  return path;
}

void DriverRig::startEmulator(const std::string& devices, double garbage, double bit_flips,
                              const std::string& extra_yaml) {
  const std::string config = writeConfig("emulator.yaml", "extends: @SRC@/configs/drivers/emulator.yaml\n"
                                                          "faults: {garbage_probability: " + std::to_string(garbage) +
                                                              ", bit_flip_probability: " + std::to_string(bit_flips) +
                                                              ", seed: 7}\n" + extra_yaml);
  emulator_ = std::make_unique<ChildProcess>(
      std::vector<std::string>{binDir() + "/cairn-device-emulator", "--config", config, "--lcm-url", url_,
                               "--link-dir", dir_ + "/dev", "--devices", devices},
      dir_ + "/emulator.log");
}

void DriverRig::startDriver(const std::string& driver, const std::string& overrides_yaml) {
  const std::string config = writeConfig(driver + ".yaml", "extends: @SRC@/configs/drivers/" + driver +
                                                               "_emulated.yaml\ndriver:\n  serial: {device: " +
                                                               devicePath(driver) + "}\n  latency_correction_s: 0.0\n" +
                                                               overrides_yaml);
  driver_ = std::make_unique<ChildProcess>(
      std::vector<std::string>{binDir() + "/cairn-" + driver + "-driver", "--config", config, "--lcm-url", url_},
      dir_ + "/" + driver + ".log");
}

bool DriverRig::waitFor(const std::function<bool()>& done, double seconds) {
  return waitUntil(done, [this] { pump(); }, std::chrono::milliseconds(static_cast<int>(seconds * 1000)));
}

const cairn::process_status_t* DriverRig::status(const std::string& channel) const {
  const auto it = statuses_.find(channel);
  return it == statuses_.end() ? nullptr : &it->second;
}

int64_t DriverRig::dropped(const std::string& status_channel, const std::string& channel) const {
  const auto* s = status(status_channel);
  if (!s) return -1;
  for (const auto& c : s->channels) {
    if (c.channel == channel) return c.dropped;
  }
  return 0;
}

}  // namespace cairn::testing
