#pragma once

// Frames the stack does not tie together with a transform (the simulator's "world",
// fusion's "odom"), put into the view's fixed frame by the first poses of the robot seen
// in both, as an estimate is compared with ground truth aligned by the first pose. The
// fixed frame is "map" once any pose in it is seen, else "odom", else the first frame.
// The alignment of a frame is made once, from the first samples, and kept: a later one
// would hide the drift it is there to show.

#include <deque>
#include <map>
#include <string>
#include <vector>

#include "core/pose2.h"
#include "core/time.h"

namespace cairn::dashboard {

struct Alignment {
  std::string frame;              // e.g. "world"
  std::string channel;            // its pose channel that was used, e.g. "GROUND_TRUTH"
  std::string reference_channel;  // the fixed frame's, e.g. "POSE_MAP"
  Utime utime = 0;                // when
  Pose2 T_fixed_frame;
};

class FrameAlignment {
 public:
  explicit FrameAlignment(size_t samples_kept = 500) : samples_kept_(samples_kept) {}

  // A pose of the robot in `frame`; true when the fixed frame or an alignment changed.
  bool add(const std::string& channel, const std::string& frame, Utime utime, const Pose2& T_frame_base);
  const std::string& fixedFrame() const { return fixed_; }
  const std::map<std::string, Alignment>& alignments() const { return aligned_; }
  // The "align" frame for the page.
  std::string frame() const;

 private:
  struct Sample {
    Utime utime;
    Pose2 pose;
  };
  struct Track {
    std::string channel;
    std::vector<Sample> first;  // the first samples_kept poses
    std::deque<Sample> recent;  // and the last ones, for a track that begins later
  };
  // The sample of a track nearest in time to t.
  static const Sample& nearest(const Track& track, Utime t);
  bool align(const std::string& frame);

  size_t samples_kept_;
  std::string fixed_;
  std::map<std::string, Track> tracks_;  // by frame: the first channel seen in it
  std::map<std::string, Alignment> aligned_;
};

}  // namespace cairn::dashboard
