#include "bus/runtime.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <optional>

#include <spdlog/spdlog.h>

#include "bus/lcm_bus.h"
#include "bus/log_file.h"
#include "bus/offline_bus.h"
#include "bus/offline_progress.h"
#include "bus/status.h"

namespace cairn::bus {
namespace {

std::atomic<bool> g_signal_stop{false};

void onSignal(int) { g_signal_stop = true; }

std::string hostName() {
  char buffer[256] = {0};
  if (gethostname(buffer, sizeof buffer - 1) != 0) return "unknown";
  return buffer;
}

// Wall time since construction.
class WallClock {
 public:
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// About once a second, to a terminal or with --progress: otherwise (stderr piped into a test's
// or a bench's log) the summary alone, so that captured output stays short.
bool progressWanted(const ProcessFlags& flags) { return flags.progress || ::isatty(STDERR_FILENO) != 0; }

void reportProgress(OfflineProgress& progress, bool wanted, Utime log_now, double wall_s) {
  if (!wanted) return;
  if (auto line = progress.update(log_now, wall_s)) std::fprintf(stderr, "%s\n", line->c_str());
}

}  // namespace

Runtime::Runtime(std::string default_name, ProcessFlags flags)
    : name_(flags.name.empty() ? std::move(default_name) : flags.name), flags_(std::move(flags)) {
  if (offline()) {
    if (flags_.offline_output.empty()) throw options::Error(name_ + ": offline mode needs -o OUT.lcmlog");
    if (!flags_.offline_input.empty() && flags_.duration_s > 0) {
      throw options::Error(name_ + ": --duration is for sources; a run over --offline lasts as long as its log");
    }
    output_ = std::make_unique<LogWriter>(flags_.offline_output);
    auto bus = std::make_unique<OfflineBus>(output_.get());
    offline_bus_ = bus.get();
    bus_ = std::move(bus);
  } else {
    bus_ = std::make_unique<LcmBus>(flags_.lcm_url);
  }
  every(1.0, [this] { publishStatus(); });
}

Runtime::~Runtime() = default;

void Runtime::every(double period_s, std::function<void()> fn) {
  const Utime period = std::max<Utime>(1, secondsToUtime(period_s));
  timers_.push_back({period, 0, std::move(fn)});
}

void Runtime::onShutdown(std::function<void()> fn) { shutdown_hooks_.push_back(std::move(fn)); }

std::string Runtime::statusChannel() const { return statusChannelOf(name_); }

void Runtime::publishStatus() {
  const double uptime_s = utimeToSeconds(now() - start_utime_);
  bus_->publish(statusChannel(), makeProcessStatus(*bus_, name_, offline() ? "offline" : hostName(),
                                                   offline() ? 0 : static_cast<int>(getpid()), offline(),
                                                   uptime_s, state_));
}

void Runtime::startTimers(Utime t0) {
  start_utime_ = t0;
  for (Timer& timer : timers_) timer.next_due = t0 + timer.period;
}

Utime Runtime::nextTimerDue() const {
  Utime due = INT64_MAX;
  for (const Timer& timer : timers_) due = std::min(due, timer.next_due);
  return due;
}

void Runtime::fireTimersUpTo(Utime t) {
  // Fire in time order so that offline output does not depend on registration order.
  while (!timers_.empty()) {
    auto it = std::min_element(timers_.begin(), timers_.end(),
                               [](const Timer& a, const Timer& b) { return a.next_due < b.next_due; });
    if (it->next_due > t) break;
    const Utime due = it->next_due;
    it->next_due += it->period;
    if (offline_bus_) offline_bus_->setNow(due);
    auto fn = it->fn;  // the callback may add timers
    fn();
    if (offline_bus_) offline_bus_->handleAll();
  }
}

void Runtime::shutdown() {
  for (auto& hook : shutdown_hooks_) hook();
  setState("stopped");
  publishStatus();
  if (offline_bus_) offline_bus_->handleAll();
  if (output_) output_->flush();
}

int Runtime::run() {
  // Live and offline alike, SIGINT and SIGTERM end the loop and run the shutdown hooks (the
  // mapper saves its state there), instead of killing the process mid-log.
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  if (!offline()) return runLive();
  return flags_.offline_input.empty() ? runGenerate() : runOffline();
}

int Runtime::runGenerate() {
  const WallClock wall;
  const Utime end = flags_.start_utime + secondsToUtime(flags_.duration_s);
  OfflineProgress progress(name_, flags_.start_utime, end, flags_.progress_interval_s);
  const bool progress_wanted = progressWanted(flags_);
  offline_bus_->setNow(flags_.start_utime);
  startTimers(flags_.start_utime);
  while (!stop_requested_ && !g_signal_stop && nextTimerDue() <= end) {
    fireTimersUpTo(nextTimerDue());
    reportProgress(progress, progress_wanted, now(), wall.seconds());
  }
  offline_bus_->setNow(std::min(end, std::max(now(), flags_.start_utime)));
  shutdown();
  const double wall_s = wall.seconds();
  std::fprintf(stderr, "%s\n", progress.summary(output_->eventsWritten(), now(), wall_s).c_str());
  spdlog::info("{}: generated {:.1f} s of log time in {:.2f} s ({:.0f}x real time), {} events", name_,
               flags_.duration_s, wall_s, flags_.duration_s / std::max(wall_s, 1e-9), output_->eventsWritten());
  return exit_code_;
}

int Runtime::runLive() {
  startTimers(now());
  spdlog::info("{}: live on {}", name_, static_cast<LcmBus&>(*bus_).url());
  while (!stop_requested_ && !g_signal_stop) {
    fireTimersUpTo(now());
    const Utime wait_us = std::clamp<Utime>(nextTimerDue() - now(), 0, 100'000);
    bus_->handle(static_cast<int>((wait_us + 999) / 1000));
  }
  shutdown();
  return exit_code_;
}

int Runtime::runOffline() {
  LogReader input(flags_.offline_input);
  const WallClock wall;
  int64_t events = 0;
  std::optional<OfflineProgress> progress;
  const bool progress_wanted = progressWanted(flags_);
  Utime last_utime = 0;
  while (!stop_requested_ && !g_signal_stop) {
    auto event = input.next();
    if (!event) break;
    if (!progress) {
      startTimers(event->utime);
      progress.emplace(name_, event->utime, lastEventUtime(flags_.offline_input), flags_.progress_interval_s);
    }
    reportProgress(*progress, progress_wanted, event->utime, wall.seconds());
    last_utime = event->utime;
    fireTimersUpTo(event->utime);
    offline_bus_->setNow(event->utime);
    if (flags_.copy_input) output_->write(event->utime, event->channel, event->data.data(), event->data.size());
    offline_bus_->inject(event->channel, event->utime, event->data.data(), static_cast<int>(event->data.size()));
    offline_bus_->handleAll();
    ++events;
  }
  for (const auto& problem : input.problems()) spdlog::warn("{}", problem);
  shutdown();
  const double wall_s = wall.seconds();
  if (!progress) progress.emplace(name_, 0, std::nullopt);
  std::fprintf(stderr, "%s\n", progress->summary(events, last_utime, wall_s).c_str());
  spdlog::info("{}: offline: {} events, {:.1f} MB in {:.2f} s ({:.1f} MB/s), {} log problems, {} events out", name_,
               events, input.offset() / 1e6, wall_s, input.offset() / 1e6 / std::max(wall_s, 1e-9),
               input.problems().size(), output_->eventsWritten());
  return exit_code_;
}

int runProcess(int argc, char** argv, const ProcessInfo& info, const std::function<void(Runtime&)>& setup,
               const std::function<void(CLI::App&)>& add_flags) {
  CLI::App app{helpText(info), "cairn-" + info.program};
  ProcessFlags flags;
  addStandardFlags(app, info, flags);
  if (add_flags) add_flags(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  spdlog::set_level(spdlog::level::from_str(flags.log_level));
  spdlog::set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
  try {
    Runtime runtime(info.program, flags);
    setup(runtime);
    return runtime.run();
  } catch (const options::Error& e) {
    spdlog::error("{}", e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("cairn-{}: {}", info.program, e.what());
    return 1;
  }
}

}  // namespace cairn::bus
