#pragma once

// A velocity command multiplexer, as ROS's twist_mux: each input (teleop, the planner,
// ...) has a priority and a timeout. The freshest-enough input with the highest priority
// holds the output and its commands pass; the others are counted as overridden. An input
// silent for longer than its timeout releases the output, to the next fresh input below
// it, or to nobody: then one stop is sent, so that a dead-man release that went silent
// (a closed page, a lost link) stops the robot instead of leaving its last command on.
// A teleop stop (zero) is a command like any other: it holds the output, and the robot
// stands, until teleop has been silent for its timeout and hands back to the planner.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/options.h"
#include "core/time.h"
#include "planning/velocity_limiter.h"

namespace cairn::planning {

struct CmdMuxInputOptions {
  std::string name;        // shown as the holder in the status, e.g. "teleop"
  std::string channel;     // e.g. CMD_VEL_TELEOP
  int priority = 0;        // the higher wins
  double timeout_s = 0.5;  // silent this long: released
  template <class V> void visit(V& v) {
    v("name", name);
    v("channel", channel);
    v("priority", priority, options::Range(0, 1000));
    v("timeout_s", timeout_s, options::Range(0.01, 60.0));
  }
  bool isValid(std::string* error) const;
};

struct CmdMuxOptions {
  std::vector<CmdMuxInputOptions> inputs;
  template <class V> void visit(V& v) { v("inputs", inputs); }
  // At least one input; names, channels and priorities distinct.
  bool isValid(std::string* error) const;
};

struct CmdMuxInputCounts {
  int64_t received = 0;
  int64_t forwarded = 0;
  int64_t overridden = 0;  // arrived while an input of higher priority held the output
  int64_t rejected = 0;    // not finite
};

class CmdMux {
 public:
  explicit CmdMux(const CmdMuxOptions& options);

  // A command from input `input` (an index into options.inputs) received at bus time
  // `now`. Returns it when that input holds the output: the command to publish.
  std::optional<Twist> onCommand(size_t input, const Twist& cmd, Utime now);
  // Releases inputs silent beyond their timeout. Returns a stop when the output has just
  // lost its last holder; call it a few times per shortest timeout.
  std::optional<Twist> update(Utime now);

  // The input holding the output since the last call, if any.
  std::optional<size_t> holder() const { return holder_; }
  // Its name, or "idle".
  std::string holderName() const;
  const CmdMuxInputCounts& counts(size_t input) const { return inputs_.at(input).counts; }
  int64_t stops() const { return stops_; }  // stops sent on release
  const CmdMuxOptions& options() const { return options_; }

 private:
  struct Input {
    std::optional<Utime> last;  // receive time of its last command
    CmdMuxInputCounts counts;
  };
  std::optional<size_t> freshest(Utime now) const;

  CmdMuxOptions options_;
  std::vector<Input> inputs_;
  std::optional<size_t> holder_;
  int64_t stops_ = 0;
};

}  // namespace cairn::planning
