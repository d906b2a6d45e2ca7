// cairn-logger: records every channel to an LCM log (the format lcm-logplayer replays), with
// lcm-logger's command line. It is lcm-logger with one difference that matters under load:
// LCM's receive thread keeps at most 30 messages per subscription waiting for the thread
// that handles them and silently drops the rest, so lcm-logger loses a burst whenever its
// main thread is 30 messages behind (30 ms at 1,000 msg/s on a busy 2-core machine). Here
// that queue is --receive-queue messages deep, the writing is on its own thread (the
// unwritten backlog bounded by --max-unwritten-mb) and every drop is counted in its status.
//   cairn-logger [-q] [-s] [-i] [-f] [--split-mb MB] [-c REGEX] PATH
//   cairn-logger --offline IN.lcmlog -o STATUS.lcmlog [-c REGEX] PATH   (a copy of IN, filtered)
// Its STATUS_LOGGER state: the current file, events written, MB, drops.

#include <memory>

#include <spdlog/spdlog.h>

#include "bus/log_recorder.h"
#include "bus/runtime.h"

namespace cairn::logger {

struct Flags {
  bus::LogRecorderOptions recorder;
  std::string channel = ".*";
  int receive_queue = 20'000;
  double flush_interval_ms = 100.0;
  bool quiet = false;
};

void attach(bus::Runtime& rt, Flags flags) {
  flags.recorder.flush_interval_s = flags.flush_interval_ms / 1000.0;
  if (flags.receive_queue < 1) throw options::Error("logger: --receive-queue must be >= 1");
  auto recorder = std::make_shared<bus::LogRecorder>(flags.recorder);
  spdlog::info("logger: recording {} to {}", flags.channel, recorder->counts().file);
  rt.bus().setReceiveQueue(flags.receive_queue);
  rt.bus().subscribeRaw(flags.channel, [&rt, recorder](const bus::RawMessage& m) {
    if (!recorder->record(m.recv_utime, m.channel, m.data, static_cast<size_t>(m.size))) {
      rt.bus().countDropped(m.channel, recorder->counts().write_error.empty() ? "unwritten backlog full" : "write failed");
    }
  });
  auto last_report = std::make_shared<Utime>(0);
  const auto describe = [recorder] {
    const auto c = recorder->counts();
    return fmt::format("{}: {} written, {:.1f} MB, {} dropped", c.file, c.written, c.bytes_in_files / 1e6,
                       c.dropped_backlog + c.dropped_write);
  };
  rt.every(1.0, [&rt, recorder, describe, last_report, quiet = flags.quiet] {
    const auto c = recorder->counts();
    if (!c.write_error.empty()) {
      spdlog::error("logger: {}; stopping", c.write_error);
      rt.setState("failed: " + c.write_error);
      rt.requestStop(1);
      return;
    }
    rt.setState("recording " + describe());
    if (!quiet && rt.now() - *last_report >= 10'000'000) {
      spdlog::info("logger: {}", describe());
      *last_report = rt.now();
    }
  });
  rt.onShutdown([&rt, recorder, describe] {
    recorder->drain();
    const auto c = recorder->counts();
    spdlog::info("logger: {} in {} file(s); {} dropped for the backlog, {} to write errors", describe(), c.files,
                 c.dropped_backlog, c.dropped_write);
    if (!c.write_error.empty()) rt.requestStop(1);
  });
}

}  // namespace cairn::logger

const cairn::bus::ProcessInfo kInfo{
    "logger", "records every channel (or those matching -c) to an LCM log, as lcm-logger, losing nothing under load",
    {".*"}, {}, cairn::bus::kReplaysLog, /*config=*/false};

int main(int argc, char** argv) {
  auto flags = std::make_shared<cairn::logger::Flags>();
  return cairn::bus::runProcess(
      argc, argv, kInfo, [flags](cairn::bus::Runtime& rt) { cairn::logger::attach(rt, *flags); },
      [flags](CLI::App& app) {
        auto& r = flags->recorder;
        app.add_option("path", r.path, "log file (a strftime pattern with -s)")->required();
        app.add_flag("-s,--strftime", r.use_strftime, "PATH is a strftime pattern (local time)");
        app.add_flag("-i,--increment", r.increment, "PATH.00, PATH.01, ...: never overwrite a file");
        app.add_flag("-f,--force", r.force, "overwrite PATH if it exists");
        app.add_option("--split-mb", r.split_mb, "with -i: a new file past this many MB");
        app.add_option("-m,--max-unwritten-mb", r.max_unwritten_mb, "received but unwritten data held before dropping");
        app.add_option("-u,--flush-interval", flags->flush_interval_ms, "flush and fdatasync at most every MS milliseconds");
        app.add_option("-c,--channel", flags->channel, "record only channels matching this regular expression");
        app.add_option("--receive-queue", flags->receive_queue, "messages that may wait for the handler before LCM drops");
        app.add_flag("-q,--quiet", flags->quiet, "no summary line every 10 s");
      });
}
