#include "playback.h"

#include <algorithm>

#include "bus/msg_conversion.h"
#include "cairn/pose2_stamped_t.hpp"
#include "frame_writer.h"

namespace cairn::dashboard {

Playback::Playback(std::string path, FrameSink& sink, PlotSampler& plots, const DashboardOptions& options)
    : path_(std::move(path)), sink_(sink), plots_(plots), options_(options) {
  worker_ = std::thread([this] {
    try {
      built_ = std::make_unique<LogIndex>(LogIndex::build(path_, &progress_, &cancel_));
    } catch (const std::exception& e) {
      build_error_ = e.what();
    }
    indexed_.store(true, std::memory_order_release);
  });
}

Playback::~Playback() {
  cancel_ = true;
  worker_.join();
}

void Playback::takeIndex() {
  if (index_ || !error_.empty() || !indexed_.load(std::memory_order_acquire)) return;
  if (!built_ || built_->events == 0) {
    error_ = build_error_.empty() ? path_ + ": no events in this log" : build_error_;
    return;
  }
  index_ = std::move(built_);
  reader_ = std::make_unique<bus::LogReader>(path_);
  primeAlignment();
  seek(0.0);
}

void Playback::primeAlignment() {
  const Utime until = index_->start_utime + secondsToUtime(60.0);
  reader_->seek(0);
  for (int n = 0; n < 100000; ++n) {
    const auto event = reader_->next();
    if (!event || event->utime > until) break;
    if (typeOf(event->channel) != "pose2_stamped_t") continue;
    cairn::pose2_stamped_t msg;
    if (msg.decode(event->data.data(), 0, static_cast<int>(event->data.size())) != static_cast<int>(event->data.size())) continue;
    alignment_.add(event->channel, msg.frame_id, msg.utime, bus::fromMsg(msg));
  }
}

void Playback::rebuildView() {
  view_.reset();
  sink_.reset();
  bus_ = std::make_unique<bus::MemoryBus>();
  view_ = std::make_unique<DashboardView>(*bus_, sink_, plots_, alignment_, options_);
  next_.reset();
}

void Playback::inject(const bus::LogEvent& event) {
  bus_->setNow(event.utime);
  bus_->inject(event.channel, event.utime, event.data.data(), static_cast<int>(event.data.size()));
  bus_->handleAll();
  ++events_played_;
  if (event.utime >= next_second_) {
    view_->everySecond();
    next_second_ = event.utime + secondsToUtime(1.0);
  }
}

void Playback::seek(double t_s) {
  if (!index_) return;
  const Utime duration = index_->end_utime - index_->start_utime;
  position_ = index_->start_utime + std::clamp<Utime>(secondsToUtime(t_s), 0, duration);
  at_end_ = false;
  rebuildView();
  next_second_ = 0;
  // Each channel's latest message before the checkpoint, in log order, then the rest.
  const LogIndex::Checkpoint& checkpoint = index_->checkpointAt(position_);
  std::vector<int64_t> offsets;
  for (int64_t offset : checkpoint.last_offsets) {
    if (offset >= 0) offsets.push_back(offset);
  }
  std::sort(offsets.begin(), offsets.end());
  for (int64_t offset : offsets) {
    reader_->seek(offset);
    if (auto event = reader_->next()) inject(*event);
  }
  reader_->seek(checkpoint.offset);
  playTo(position_, 1 << 30);
  view_->everySecond();
  view_->flush(true);
}

void Playback::playTo(Utime until, int max_events) {
  for (int n = 0; n < max_events; ++n) {
    if (!next_) next_ = reader_->next();
    if (!next_) {
      at_end_ = true;
      playing_ = false;
      position_ = index_->end_utime;
      return;
    }
    if (next_->utime > until) {
      position_ = until;
      return;
    }
    inject(*next_);
    position_ = std::max(position_, next_->utime);
    next_.reset();
  }
  // Behind: the clock waits for the log rather than skipping events.
}

void Playback::tick(double wall_now_s, int max_events) {
  takeIndex();
  const double dt = last_wall_s_ < 0 ? 0.0 : wall_now_s - last_wall_s_;
  last_wall_s_ = wall_now_s;
  if (!index_) return;
  if (playing_) playTo(position_ + secondsToUtime(dt * speed_), max_events);
  view_->flush(!playing_);
}

void Playback::play() {
  if (!index_) return;
  if (at_end_) seek(0.0);
  playing_ = true;
  last_wall_s_ = -1.0;  // the log moves from the next tick on, not by the time it was paused
}

void Playback::pause() { playing_ = false; }

void Playback::setSpeed(double speed) { speed_ = std::clamp(speed, 0.05, 50.0); }

std::string Playback::typeOf(const std::string& channel) const {
  if (!index_) return "";
  for (size_t i = 0; i < index_->channels.size(); ++i) {
    if (index_->channels[i] == channel) return index_->types[i];
  }
  return "";
}

std::string Playback::stateFrame() const {
  const std::string state = !error_.empty() ? "error" : !index_ ? "indexing" : at_end_ ? "ended" : playing_ ? "playing" : "paused";
  FrameWriter frame("playback", 10);
  frame.field("path", path_).field("state", state).field("error", error_).field("progress", progress_.load());
  frame.field("start_utime", index_ ? index_->start_utime : 0);
  frame.field("duration_s", index_ ? utimeToSeconds(index_->end_utime - index_->start_utime) : 0.0);
  frame.field("position_s", index_ ? utimeToSeconds(position_ - index_->start_utime) : 0.0);
  frame.field("speed", speed_).field("events", index_ ? index_->events : 0).field("played", events_played_);
  return frame.str();
}

}  // namespace cairn::dashboard
