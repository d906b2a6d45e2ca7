#include "bus/log_recorder.h"

#include <cmath>
#include <ctime>
#include <filesystem>
#include <stdexcept>

#include "bus/log_file.h"
#include "core/options.h"

namespace cairn::bus {
namespace {

std::string formatTime(const std::string& pattern) {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  std::vector<char> out(pattern.size() + 256);
  const size_t n = std::strftime(out.data(), out.size(), pattern.c_str(), &local);
  if (n == 0 && !pattern.empty()) throw options::Error("log file pattern too long after strftime: " + pattern);
  return std::string(out.data(), n);
}

}  // namespace

void validate(const LogRecorderOptions& options) {
  if (options.path.empty()) throw options::Error("log file: no path given");
  if (!std::isfinite(options.split_mb) || options.split_mb < 0) throw options::Error("split_mb must be >= 0");
  if (options.split_mb > 0 && !options.increment) {
    throw options::Error("split_mb needs increment (so that a split never overwrites a file)");
  }
  if (!std::isfinite(options.max_unwritten_mb) || options.max_unwritten_mb <= 0) {
    throw options::Error("max_unwritten_mb must be > 0");
  }
  if (!std::isfinite(options.flush_interval_s) || options.flush_interval_s < 0) {
    throw options::Error("flush_interval_s must be >= 0");
  }
  if (options.force && options.increment) throw options::Error("force and increment exclude each other");
}

LogRecorder::LogRecorder(LogRecorderOptions options) : options_(std::move(options)) {
  validate(options_);
  counts_.max_unwritten_bytes = static_cast<int64_t>(options_.max_unwritten_mb * 1024 * 1024);
  openNext();
  thread_ = std::thread([this] { writeLoop(); });
}

LogRecorder::~LogRecorder() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_writer_.notify_all();
  thread_.join();
}

std::string LogRecorder::nextPath() {
  const std::string prefix = options_.use_strftime ? formatTime(options_.path) : options_.path;
  if (!options_.increment) {
    if (!options_.force && std::filesystem::exists(prefix)) {
      throw std::runtime_error("refusing to overwrite " + prefix + " (force to overwrite, or increment)");
    }
    return prefix;
  }
  if (prefix != prefix_) next_increment_ = 0;  // a new strftime prefix counts from .00 again
  prefix_ = prefix;
  for (;;) {
    char suffix[16];
    std::snprintf(suffix, sizeof suffix, ".%02d", next_increment_++);
    const std::string path = prefix + suffix;
    if (!std::filesystem::exists(path)) return path;
  }
}

void LogRecorder::openNext() {
  const std::string path = nextPath();
  const auto dir = std::filesystem::path(path).parent_path();
  if (!dir.empty()) std::filesystem::create_directories(dir);
  writer_.reset();  // closes the previous file first
  writer_ = std::make_unique<LogWriter>(path);
  std::lock_guard lock(mutex_);
  counts_.file = path;
  ++counts_.files;
}

bool LogRecorder::record(Utime utime, const std::string& channel, const void* data, size_t size) {
  const auto* p = static_cast<const uint8_t*>(data);
  Event event{utime, channel, std::vector<uint8_t>(p, p + size)};
  const int64_t cost = costOf(event);
  {
    std::lock_guard lock(mutex_);
    if (!counts_.write_error.empty()) {
      ++counts_.dropped_write;
      return false;
    }
    if (counts_.unwritten_bytes + cost > counts_.max_unwritten_bytes) {
      ++counts_.dropped_backlog;
      return false;
    }
    counts_.unwritten_bytes += cost;
    ++counts_.recorded;
    queue_.push_back(std::move(event));
  }
  wake_writer_.notify_one();
  return true;
}

void LogRecorder::drain() {
  std::unique_lock lock(mutex_);
  sync_requested_ = true;
  wake_writer_.notify_one();
  // After a failed write too: the writer goes on taking what was queued (counting it lost),
  // so that every event handed over is written or counted once drain() returns.
  written_.wait(lock, [this] { return queue_.empty() && !writing_ && !sync_requested_; });
}

LogRecorderCounts LogRecorder::counts() const {
  std::lock_guard lock(mutex_);
  return counts_;
}

void LogRecorder::writeLoop() {
  const int64_t split_bytes = static_cast<int64_t>(options_.split_mb * 1024 * 1024);
  const Utime flush_every = secondsToUtime(options_.flush_interval_s);
  std::deque<Event> batch;
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_writer_.wait_for(lock, std::chrono::milliseconds(100),
                          [this] { return stopping_ || sync_requested_ || !queue_.empty(); });
    batch.swap(queue_);
    writing_ = !batch.empty();
    const bool stopping = stopping_;
    const bool sync = sync_requested_ || stopping;
    sync_requested_ = false;
    lock.unlock();
    int64_t cost = 0, bytes = 0, written = 0;
    std::string error;
    try {
      for (const Event& event : batch) {
        const int64_t in_file = writer_->bytesWritten();
        if (split_bytes > 0 && in_file > 0 && in_file + static_cast<int64_t>(event.data.size()) > split_bytes) {
          writer_->sync();
          openNext();
        }
        const int64_t before = writer_->bytesWritten();
        writer_->write(event.utime, event.channel, event.data.data(), event.data.size());
        bytes += writer_->bytesWritten() - before;
        cost += costOf(event);
        ++written;
      }
      const Utime now = wallUtime();
      if (sync || (!batch.empty() && now - last_flush_ >= flush_every)) {
        writer_->sync();
        last_flush_ = now;
      }
    } catch (const std::exception& e) {
      error = e.what();
      for (size_t i = static_cast<size_t>(written); i < batch.size(); ++i) cost += costOf(batch[i]);
    }
    const int64_t failed = static_cast<int64_t>(batch.size()) - written;
    batch.clear();
    lock.lock();
    counts_.unwritten_bytes -= cost;
    counts_.written += written;
    counts_.dropped_write += failed;
    counts_.bytes_in_files += bytes;
    if (!error.empty() && counts_.write_error.empty()) counts_.write_error = error;
    writing_ = false;
    written_.notify_all();
    if (stopping && queue_.empty()) return;
  }
}

}  // namespace cairn::bus
