#include "planning/cmd_mux.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/options_check.h"

namespace cairn::planning {

namespace {

bool fail(std::string* error, const std::string& reason) {
  if (error) *error = reason;
  return false;
}

}  // namespace

bool CmdMuxInputOptions::isValid(std::string* error) const {
  if (name.empty()) return fail(error, "name must not be empty");
  if (channel.empty()) return fail(error, "channel must not be empty");
  return true;
}

bool CmdMuxOptions::isValid(std::string* error) const {
  if (inputs.empty()) return fail(error, "inputs: at least one input is needed");
  std::set<std::string> names, channels;
  std::set<int> priorities;
  for (const CmdMuxInputOptions& input : inputs) {
    if (!names.insert(input.name).second) return fail(error, "inputs: the name '" + input.name + "' appears twice");
    if (!channels.insert(input.channel).second) {
      return fail(error, "inputs: the channel '" + input.channel + "' appears twice");
    }
    // Two inputs of equal rank would take the output from each other at every message.
    if (!priorities.insert(input.priority).second) {
      return fail(error, "inputs: the priority " + std::to_string(input.priority) + " appears twice");
    }
  }
  return true;
}

CmdMux::CmdMux(const CmdMuxOptions& options)
    : options_(options::checked(options, "cmd_mux")), inputs_(options.inputs.size()) {}

std::optional<size_t> CmdMux::freshest(Utime now) const {
  std::optional<size_t> best;
  for (size_t i = 0; i < inputs_.size(); ++i) {
    const auto& last = inputs_[i].last;
    if (!last || now - *last > secondsToUtime(options_.inputs[i].timeout_s)) continue;
    if (!best || options_.inputs[i].priority > options_.inputs[*best].priority) best = i;
  }
  return best;
}

std::optional<Twist> CmdMux::onCommand(size_t input, const Twist& cmd, Utime now) {
  Input& in = inputs_.at(input);
  ++in.counts.received;
  if (!std::isfinite(cmd.vx_mps) || !std::isfinite(cmd.yaw_rate_radps)) {
    ++in.counts.rejected;
    return std::nullopt;
  }
  in.last = in.last ? std::max(*in.last, now) : now;
  holder_ = freshest(now);
  if (holder_ != input) {
    ++in.counts.overridden;
    return std::nullopt;
  }
  ++in.counts.forwarded;
  return cmd;
}

std::optional<Twist> CmdMux::update(Utime now) {
  const std::optional<size_t> previous = holder_;
  holder_ = freshest(now);
  if (previous && !holder_) {
    ++stops_;
    return Twist{};
  }
  return std::nullopt;
}

std::string CmdMux::holderName() const { return holder_ ? options_.inputs[*holder_].name : "idle"; }

}  // namespace cairn::planning
