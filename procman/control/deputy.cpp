#include "control/deputy.h"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "control/lcm_url.h"
#include "control/monotonic_clock.h"

namespace cairn::procman {
Deputy::Deputy(std::string host, std::string log_dir, BackOffOptions back_off)
    : host_(std::move(host)), log_dir_(std::move(log_dir)), back_off_(back_off) {
  if (!log_dir_.empty()) std::filesystem::create_directories(log_dir_);
}

Deputy::~Deputy() { stopAll(2.0); }

CommandSpec Deputy::withLcmUrl(CommandSpec spec) const {
  const std::string url = withReceiveBuffer(commandLcmUrl(spec.env, std::getenv("LCM_DEFAULT_URL")), lcm_receive_buffer_bytes_);
  const std::string key = "LCM_DEFAULT_URL=";
  bool replaced = false;
  for (std::string& entry : spec.env) {
    if (entry.rfind(key, 0) == 0) {
      entry = key + url;
      replaced = true;
    }
  }
  if (!replaced) spec.env.push_back(key + url);
  return spec;
}

void Deputy::applyOrders(const std::vector<CommandOrder>& ordered) {
  for (auto& [name, entry] : commands_) entry.ordered = false;
  for (const CommandOrder& given : ordered) {
    if (!mine(given)) continue;
    CommandOrder order = given;
    order.spec = withLcmUrl(given.spec);
    auto it = commands_.find(order.spec.name);
    if (it == commands_.end()) {
      const std::string log = log_dir_.empty() ? "" : log_dir_ + "/" + order.spec.name + ".log";
      Entry entry;
      entry.command = std::make_unique<ManagedCommand>(order.spec, log, back_off_);
      entry.restart_generation = order.restart_generation;
      it = commands_.emplace(order.spec.name, std::move(entry)).first;
    }
    Entry& entry = it->second;
    entry.ordered = true;
    entry.command->setSpec(order.spec);
    entry.command->setRun(order.run);
    if (order.restart_generation != entry.restart_generation) {
      entry.restart_generation = order.restart_generation;
      entry.command->requestRestart();
    }
  }
  for (auto& [name, entry] : commands_) {
    if (!entry.ordered) entry.command->setRun(false);
  }
}

void Deputy::tick(double now_s) {
  for (auto it = commands_.begin(); it != commands_.end();) {
    it->second.command->tick(now_s);
    if (!it->second.ordered && !it->second.command->isAlive()) {
      it = commands_.erase(it);
    } else {
      ++it;
    }
  }
}

std::vector<DeputyCommandStatus> Deputy::statuses() const {
  std::vector<DeputyCommandStatus> all;
  for (const auto& [name, entry] : commands_) all.push_back({entry.command->status(), entry.restart_generation});
  return all;
}

std::vector<OutputLine> Deputy::takeOutput() {
  std::vector<OutputLine> lines;
  for (auto& [name, entry] : commands_) {
    for (auto& line : entry.command->output().takeNewLines()) lines.push_back({name, std::move(line)});
  }
  return lines;
}

bool Deputy::anyAlive() const {
  for (const auto& [name, entry] : commands_) {
    if (entry.command->isAlive()) return true;
  }
  return false;
}

bool Deputy::stopAll(double timeout_s) {
  for (auto& [name, entry] : commands_) entry.command->setRun(false);
  const double deadline = monotonicSeconds() + timeout_s;
  while (anyAlive() && monotonicSeconds() < deadline) {
    for (auto& [name, entry] : commands_) entry.command->tick(monotonicSeconds());
    // Children end asynchronously; nothing to wait on but their exit.
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return !anyAlive();
}

}  // namespace cairn::procman
