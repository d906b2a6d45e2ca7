#pragma once

// One LCM log played back for one page, as lcm-logplayer would but into the page only:
// the log is indexed on a worker thread (log_index.h), then read at the page's speed
// into an in-memory bus that a DashboardView of its own watches. Nothing reaches the
// live bus. Seeking rebuilds the view from each channel's latest message before the
// new position, so every panel shows the log's state at that time.

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "bus/log_file.h"
#include "bus/memory_bus.h"
#include "dashboard_view.h"
#include "log_index.h"

namespace cairn::dashboard {

class Playback {
 public:
  // Starts indexing `path`; the sink and sampler outlive the playback.
  Playback(std::string path, FrameSink& sink, PlotSampler& plots, const DashboardOptions& options);
  ~Playback();
  Playback(const Playback&) = delete;
  Playback& operator=(const Playback&) = delete;

  // Called every few tens of milliseconds: plays on by the wall time since the last call
  // times the speed (reading at most max_events), and sends the view's frames.
  void tick(double wall_now_s, int max_events = 20000);
  void play();
  void pause();
  // To t_s seconds after the log's first event (clamped to the log).
  void seek(double t_s);
  void setSpeed(double speed);  // clamped to [0.05, 50]

  bool ready() const { return index_ != nullptr; }
  const std::string& error() const { return error_; }
  std::string typeOf(const std::string& channel) const;
  // The "playback" frame: file, state, position, duration, speed.
  std::string stateFrame() const;

 private:
  void takeIndex();
  // Feeds the log's first poses to the alignment, so that it is the log's, whatever the seek.
  void primeAlignment();
  void rebuildView();
  void inject(const bus::LogEvent& event);
  // Plays every event up to `until` (or max_events of them).
  void playTo(Utime until, int max_events);

  std::string path_;
  FrameSink& sink_;
  PlotSampler& plots_;
  DashboardOptions options_;
  FrameAlignment alignment_;
  std::atomic<double> progress_{0.0};
  std::atomic<bool> cancel_{false};
  std::atomic<bool> indexed_{false};
  std::unique_ptr<LogIndex> built_;  // written by the worker before indexed_
  std::string build_error_;          // idem
  std::thread worker_;
  std::unique_ptr<LogIndex> index_;
  std::string error_;
  std::unique_ptr<bus::LogReader> reader_;
  std::unique_ptr<bus::MemoryBus> bus_;
  std::unique_ptr<DashboardView> view_;
  std::optional<bus::LogEvent> next_;  // read but not due yet
  Utime position_ = 0;
  Utime next_second_ = 0;
  bool playing_ = false;
  bool at_end_ = false;
  double speed_ = 1.0;
  double last_wall_s_ = -1.0;
  int64_t events_played_ = 0;
};

}  // namespace cairn::dashboard
