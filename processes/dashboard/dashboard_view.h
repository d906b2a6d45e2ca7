#pragma once

// What the page shows, from one bus: the live one, or the in-memory bus a log is played
// back into (playback.h). The view subscribes to every channel it draws and turns their
// messages into frames (frames.h, table_frames.h) for a FrameSink, at most at the page's
// rates; it never publishes.

#include <chrono>
#include <cstdint>
#include <map>
#include <string>

#include "bus/bus.h"
#include "cairn/occupancy_grid_t.hpp"
#include "cairn/pm_deputy_info_t.hpp"
#include "cairn/process_status_t.hpp"
#include "cairn/static_transform_t.hpp"
#include "channel_meter.h"
#include "dashboard_options.h"
#include "frame_alignment.h"
#include "map_tiles.h"
#include "plot_sampler.h"

namespace cairn::dashboard {

// Where a view's frames go: the web server's room for that view.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // Sent now and kept for pages that join later (the latest map tile, pose ...).
  virtual void sticky(const std::string& key, const std::string& frame) = 0;
  virtual void sendTo(uint64_t session, const std::string& frame) = 0;
  // Forgets every sticky frame and tells the pages to clear what they show (a seek).
  virtual void reset() = 0;
};

class DashboardView {
 public:
  // The bus, sink, sampler and alignment outlive the view; the last two may outlive
  // several views (a playback's seeks).
  DashboardView(bus::Bus& bus, FrameSink& sink, PlotSampler& plots, FrameAlignment& alignment,
                const DashboardOptions& options);
  DashboardView(const DashboardView&) = delete;
  DashboardView& operator=(const DashboardView&) = delete;

  // Sends the throttled frames that are due (with force, every pending one: after a seek,
  // or while paused) and the plot samples; every ~50 ms of wall time.
  void flush(bool force = false);
  // The channel, process and status tables; every second of the bus's time.
  void everySecond();
  // The cairn type last seen on a channel ("" when none).
  std::string typeOf(const std::string& channel) const;
  // Counters for the status line.
  long framesOffered() const { return frames_offered_; }

 private:
  using Clock = std::chrono::steady_clock;
  struct Throttled {
    Clock::time_point last_sent{};
    std::string pending;  // the newest frame not sent yet
  };
  void subscribe();
  void onGrid(const std::string& channel, const cairn::occupancy_grid_t& msg);
  // Sent at most rate_hz times a second of wall time; the newest frame always gets out.
  void offer(const std::string& key, double rate_hz, std::string frame);

  bus::Bus& bus_;
  FrameSink& sink_;
  PlotSampler& plots_;
  FrameAlignment& alignment_;
  DashboardOptions options_;
  ChannelMeter meter_;
  std::map<std::string, MapTiles> tiles_;  // per grid channel
  std::map<std::string, Throttled> throttled_;
  std::map<std::string, double> rates_;  // per throttled key
  std::map<std::string, cairn::pm_deputy_info_t> deputies_;
  std::map<std::string, std::string> command_hosts_;
  std::map<std::string, cairn::process_status_t> statuses_;
  std::map<std::string, cairn::static_transform_t> transforms_;  // by child frame
  long frames_offered_ = 0;
};

}  // namespace cairn::dashboard
