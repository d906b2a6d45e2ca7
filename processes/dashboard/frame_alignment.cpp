#include "frame_alignment.h"

#include <algorithm>
#include <cstdlib>

#include "frame_writer.h"

namespace cairn::dashboard {

const FrameAlignment::Sample& FrameAlignment::nearest(const Track& track, Utime t) {
  const auto closer = [t](const Sample& a, const Sample& b) { return std::llabs(a.utime - t) < std::llabs(b.utime - t); };
  const Sample& first = *std::min_element(track.first.begin(), track.first.end(), closer);
  if (track.recent.empty()) return first;
  const Sample& recent = *std::min_element(track.recent.begin(), track.recent.end(), closer);
  return closer(recent, first) ? recent : first;
}

bool FrameAlignment::add(const std::string& channel, const std::string& frame, Utime utime, const Pose2& T_frame_base) {
  if (frame.empty()) return false;
  Track& track = tracks_[frame];
  if (track.channel.empty()) track.channel = channel;
  if (track.channel != channel) return false;
  if (track.first.size() < samples_kept_) {
    track.first.push_back({utime, T_frame_base});
  } else {
    track.recent.push_back({utime, T_frame_base});
    if (track.recent.size() > samples_kept_) track.recent.pop_front();
  }
  bool changed = false;
  const std::string fixed = tracks_.count("map") ? "map" : tracks_.count("odom") ? "odom" : tracks_.begin()->first;
  if (fixed != fixed_) {
    fixed_ = fixed;
    aligned_.clear();
    changed = true;
  }
  for (const auto& [name, t] : tracks_) {
    if (name != fixed_ && !aligned_.count(name)) changed = align(name) || changed;
  }
  return changed;
}

bool FrameAlignment::align(const std::string& frame) {
  const Track& reference = tracks_.at(fixed_);
  const Track& track = tracks_.at(frame);
  if (reference.first.empty() || track.first.empty()) return false;
  // Where both have begun: the later of the two first samples, matched in the other.
  const Utime t = std::max(reference.first.front().utime, track.first.front().utime);
  const Sample& a = nearest(track, t);
  const Sample& b = nearest(reference, t);
  // Too far apart in time (the other one has no sample near there yet): wait.
  if (std::llabs(a.utime - b.utime) > secondsToUtime(0.2)) return false;
  aligned_[frame] = {frame, track.channel, reference.channel, b.utime, b.pose * a.pose.inverse()};
  return true;
}

std::string FrameAlignment::frame() const {
  FrameWriter frame("align", 2);
  frame.field("fixed", fixed_);
  auto& packer = frame.key("frames");
  packer.pack_array(static_cast<uint32_t>(aligned_.size()));
  for (const auto& [name, a] : aligned_) {
    packer.pack_map(7);
    put(packer, "frame", a.frame);
    put(packer, "channel", a.channel);
    put(packer, "reference_channel", a.reference_channel);
    put(packer, "utime", a.utime);
    put(packer, "x", a.T_fixed_frame.x());
    put(packer, "y", a.T_fixed_frame.y());
    put(packer, "yaw", a.T_fixed_frame.yaw());
  }
  return frame.str();
}

}  // namespace cairn::dashboard
