#include "playback.h"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include <msgpack.hpp>

#include "bus/msg_conversion.h"
#include "cairn/pose2_stamped_t.hpp"
#include "log_index.h"
#include "testing/catch.h"

namespace cairn::dashboard {
namespace {

std::string tempLog(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("cairn_playback_test_" + std::to_string(getpid()) + "_" + name)).string();
}

// 20 s of GROUND_TRUTH at 50 Hz moving along x at 1 m/s, and one TF_STATIC at the start.
std::string writeLog(const std::string& name) {
  const std::string path = tempLog(name);
  bus::LogWriter writer(path);
  const Utime t0 = 1'700'000'000'000'000;
  cairn::static_transform_t tf{};
  tf.utime = t0;
  tf.frame_id = "base_link";
  tf.child_frame_id = "laser";
  tf.x_m = 0.1;
  std::vector<uint8_t> bytes(static_cast<size_t>(tf.getEncodedSize()));
  tf.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  writer.write(t0, "TF_STATIC", bytes.data(), bytes.size());
  for (int i = 0; i <= 1000; ++i) {
    const Utime t = t0 + 20'000 * i;
    const auto msg = bus::toStampedMsg(t, "world", "base_link", Pose2(0.02 * i, 0.0, 0.0));
    bytes.resize(static_cast<size_t>(msg.getEncodedSize()));
    msg.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
    writer.write(t, "GROUND_TRUTH", bytes.data(), bytes.size());
  }
  writer.flush();
  return path;
}

// Keeps the sticky frames as the page would see them, decoded.
struct RecordingSink : FrameSink {
  std::map<std::string, msgpack::object_handle> frames;
  int resets = 0;
  void sticky(const std::string& key, const std::string& frame) override {
    frames[key] = msgpack::unpack(frame.data(), frame.size());
  }
  void sendTo(uint64_t, const std::string&) override {}
  void reset() override {
    frames.clear();
    ++resets;
  }
  std::map<std::string, msgpack::object> map(const std::string& key) {
    std::map<std::string, msgpack::object> m;
    frames.at(key).get().convert(m);
    return m;
  }
};

}  // namespace

TEST_CASE("a log index has a checkpoint a second and each channel's last event before it") {
  const std::string path = writeLog("index");
  std::atomic<double> progress{0};
  std::atomic<bool> cancel{false};
  const LogIndex index = LogIndex::build(path, &progress, &cancel);
  CHECK(index.events == 1002);
  CHECK(index.channels == std::vector<std::string>{"TF_STATIC", "GROUND_TRUTH"});
  CHECK(index.types == std::vector<std::string>{"static_transform_t", "pose2_stamped_t"});
  CHECK(index.checkpoints.size() == 21);
  CHECK(progress == 1.0);
  const auto& middle = index.checkpointAt(index.start_utime + 10'010'000);
  CHECK(middle.utime == index.start_utime + 10'000'000);
  CHECK(middle.last_offsets[0] == 0);  // TF_STATIC, the first event
  CHECK(middle.last_offsets[1] > 0);
  std::filesystem::remove(path);
}

TEST_CASE("a seek shows the log's state at that time, aligned by the log's first pose") {
  const std::string path = writeLog("seek");
  RecordingSink sink;
  PlotSampler plots(4);
  DashboardOptions options;
  Playback playback(path, sink, plots, options);
  for (int i = 0; i < 500 && !playback.ready(); ++i) {
    playback.tick(0.0);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  REQUIRE(playback.ready());
  playback.seek(12.345);
  // The pose is the log's last one at or before 12.345 s: 12.34 s, x = 12.34 m.
  auto pose = sink.map("pose:GROUND_TRUTH");
  CHECK(pose.at("x").as<double>() == Approx(12.34));
  CHECK(pose.at("utime").as<int64_t>() == 1'700'000'000'000'000 + 12'340'000);
  CHECK(sink.frames.count("tf"));  // from before the checkpoint
  auto state = msgpack::unpack(playback.stateFrame().data(), playback.stateFrame().size());
  std::map<std::string, msgpack::object> s;
  state.get().convert(s);
  CHECK(s.at("position_s").as<double>() == Approx(12.345));
  CHECK(s.at("duration_s").as<double>() == Approx(20.0));
  CHECK(s.at("state").as<std::string>() == "paused");
  // Playing on at 2x for 1 s of wall time: 2 s of log.
  playback.setSpeed(2.0);
  playback.play();
  playback.tick(100.0);
  playback.tick(101.0);
  playback.pause();
  playback.tick(101.0);  // paused: what is pending is sent, however soon after the last frame
  pose = sink.map("pose:GROUND_TRUTH");
  CHECK(pose.at("x").as<double>() == Approx(14.34).margin(0.021));
  // To the end and past it.
  playback.seek(1e9);
  CHECK(sink.map("pose:GROUND_TRUTH").at("x").as<double>() == Approx(20.0));
  std::filesystem::remove(path);
}

TEST_CASE("a file that is not a log is reported, not played") {
  const std::string path = tempLog("garbage");
  {
    std::ofstream(path) << "not an LCM log at all";
  }
  RecordingSink sink;
  PlotSampler plots(4);
  Playback playback(path, sink, plots, DashboardOptions{});
  for (int i = 0; i < 500 && playback.error().empty(); ++i) {
    playback.tick(0.0);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  CHECK(playback.error().find("no events") != std::string::npos);
  CHECK_FALSE(playback.ready());
  std::filesystem::remove(path);
}

}  // namespace cairn::dashboard
