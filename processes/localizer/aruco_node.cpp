#include "aruco_node.h"

#include <algorithm>
#include <filesystem>
#include <memory>

#include <spdlog/spdlog.h>

#include "bus/msg_conversion.h"
#include "cairn/camera_markers_t.hpp"
#include "cairn/image_t.hpp"
#include "cairn/marker_localizer_status_t.hpp"
#include "cairn/wheel_odometry_t.hpp"
#include "localizer_messages.h"
#include "marker_messages.h"
#include "odometry_buffer.h"

namespace cairn::localizer {
namespace {

using markers::LocalizationResult;
using markers::OdometryFilter;

class ArucoNode {
 public:
  ArucoNode(bus::Runtime& rt, ArucoLocalizerProcessOptions options);
  void subscribe(const std::shared_ptr<ArucoNode>& self);
  void publishStatus();
  std::string summary() const;

 private:
  const ArucoProcessOptions& p() const { return options_.process; }
  bool withOdometry() const { return !options_.process.odometry_channel.empty(); }
  bool fromImages() const { return model_ && model_->options().concept == "image"; }
  void onMarkers(const cairn::camera_markers_t& msg);
  void onImage(const cairn::image_t& msg);
  // One frame's outcome: the pose used, or why there is none.
  void countFrame(Utime image_utime, const std::string& outcome);
  // Feeds one marker pose to the filter (or the gate); returns the frame's outcome.
  std::string usePose(Utime image_utime, const LocalizationResult& result);
  void onOdometry(Utime utime, const Pose2& T_odom_base);
  void onInitialPose(const cairn::pose2_stamped_t& msg);
  localization::LocalizationEstimate estimate(Utime utime) const;
  localization::LocalizerStatus status() const;

  bus::Runtime& rt_;
  ArucoLocalizerProcessOptions options_;
  markers::Setup setup_;
  std::unique_ptr<markers::LearnedModel> model_;
  std::unique_ptr<markers::MarkerLocalizer> localizer_;
  const markers::LearnedLocalizer* learned_ = nullptr;  // localizer_, when it is a learned model
  markers::PoseGate gate_;
  OdometryFilter filter_;
  OdometryBuffer odometry_;
  LocalizationResult last_marker_pose_;  // markers only: the last pose out
  Utime last_used_utime_ = 0;            // image stamp of the last marker pose used
  Utime newest_utime_ = 0;
  std::string last_status_ = "waiting";
  std::string last_state_;
  int64_t frames_ = 0, used_poses_ = 0, without_pose_ = 0, used_ = 0, unknown_ = 0, grazing_ = 0, outliers_ = 0;
  int64_t rejected_initial_poses_ = 0;
};

ArucoNode::ArucoNode(bus::Runtime& rt, ArucoLocalizerProcessOptions options)
    : rt_(rt),
      options_(std::move(options)),
      setup_(markers::makeSetup(options_.setup, rt.flags().config_path)),
      gate_(options_.gate),
      filter_(options_.filter),
      odometry_(options_.process.max_odometry_gap_s) {
  if (options_.learned_model.empty()) {
    localizer_ = std::make_unique<markers::AnalyticalLocalizer>(*setup_.layout, *setup_.camera, options_.analytical);
    return;
  }
  std::filesystem::path path(options_.learned_model);
  if (path.is_relative()) path = std::filesystem::path(rt.flags().config_path).parent_path() / path;
  try {
    model_ = std::make_unique<markers::LearnedModel>(markers::LearnedModel::load(path.string(), *setup_.layout));
  } catch (const std::exception& e) {
    throw options::Error(rt.flags().config_path + ": learned_model: " + e.what());
  }
  auto learned = std::make_unique<markers::LearnedLocalizer>(*setup_.layout, *model_, options_.analytical);
  learned_ = learned.get();
  localizer_ = std::move(learned);
  spdlog::info("localizer: learned model {} ({})", path.string(), localizer_->name());
}

void ArucoNode::subscribe(const std::shared_ptr<ArucoNode>& self) {
  if (fromImages()) {
    rt_.bus().subscribe<cairn::image_t>(p().image_channel, [self](const auto& msg) { self->onImage(msg); });
  } else {
    rt_.bus().subscribe<cairn::camera_markers_t>(p().markers_channel, [self](const auto& msg) { self->onMarkers(msg); });
  }
  if (!withOdometry()) return;
  if (p().odometry_type == "wheel_odometry_t") {
    rt_.bus().subscribe<cairn::wheel_odometry_t>(p().odometry_channel, [self](const cairn::wheel_odometry_t& msg) {
      self->onOdometry(msg.utime, Pose2(msg.x_m, msg.y_m, msg.yaw_rad));
    });
  } else {
    rt_.bus().subscribe<cairn::pose2_stamped_t>(p().odometry_channel, [self](const cairn::pose2_stamped_t& msg) {
      self->onOdometry(msg.utime, bus::fromMsg(msg));
    });
  }
  rt_.bus().subscribe<cairn::pose2_stamped_t>(p().initial_pose_channel,
                                              [self](const auto& msg) { self->onInitialPose(msg); });
}

void ArucoNode::onMarkers(const cairn::camera_markers_t& msg) {
  ++frames_;
  newest_utime_ = std::max(newest_utime_, msg.image_utime);
  std::string reason;
  const auto detections = markers::fromMarkersMsg(msg, &reason);
  std::string outcome;
  if (!detections) {
    rt_.bus().countDropped(p().markers_channel, reason);
    outcome = "bad_message";
  } else {
    const LocalizationResult result = localizer_->localize(*detections);
    used_ += result.used;
    unknown_ += result.unknown_id;
    grazing_ += result.grazing;
    outliers_ += result.outliers;
    // A frame the detector could not read says so ("corrupt_image"); otherwise the localizer's status.
    outcome = result.ok() ? usePose(msg.image_utime, result)
                          : (msg.status != "ok" && msg.status != "no_markers" ? msg.status : markers::toString(result.status));
  }
  countFrame(msg.image_utime, outcome);
}

void ArucoNode::onImage(const cairn::image_t& msg) {
  ++frames_;
  newest_utime_ = std::max(newest_utime_, msg.utime);
  std::string reason, outcome;
  const auto image = markers::fromImageMsg(msg, &reason);
  if (!image) {
    rt_.bus().countDropped(p().image_channel, reason);
    outcome = "bad_message";
  } else {
    const LocalizationResult result = learned_->localizeImage(*image);
    outcome = result.ok() ? usePose(msg.utime, result) : markers::toString(result.status);
  }
  countFrame(msg.utime, outcome);
}

void ArucoNode::countFrame(Utime image_utime, const std::string& outcome) {
  if (outcome == "ok" || outcome == "started") {
    ++used_poses_;
    last_used_utime_ = image_utime;
  } else {
    ++without_pose_;
  }
  last_status_ = outcome;
  if (localization::toString(status().state) != last_state_) publishStatus();
}

std::string ArucoNode::usePose(Utime image_utime, const LocalizationResult& result) {
  if (!withOdometry()) {
    if (!gate_.accept(image_utime, result.T_field_base)) return "jump_rejected";
    last_marker_pose_ = result;
    rt_.bus().publish(p().pose_channel, markers::toPoseMsg(image_utime, result, "map", "base_link"));
    return "ok";
  }
  const auto T_odom_base = odometry_.at(image_utime);
  if (!T_odom_base) {
    rt_.bus().countDropped(p().markers_channel, "no odometry at the image stamp");
    return "no_odometry";
  }
  OdometryFilter::Update update;
  if (!filter_.addMarkerPose(result.T_field_base, result.covariance, *T_odom_base, &update)) {
    rt_.bus().countDropped(p().markers_channel, "marker pose or covariance not finite");
    return "bad_pose";
  }
  switch (update) {
    case OdometryFilter::Update::kCorrected: return "ok";
    case OdometryFilter::Update::kStarted: return "started";
    case OdometryFilter::Update::kRejected: return "jump_rejected";
    case OdometryFilter::Update::kWaiting: break;
  }
  return "waiting_for_agreement";
}

void ArucoNode::onOdometry(Utime utime, const Pose2& T_odom_base) {
  if (!odometry_.add(utime, T_odom_base)) {
    rt_.bus().countDropped(p().odometry_channel, "odometry not finite or out of order");
    return;
  }
  newest_utime_ = std::max(newest_utime_, utime);
  filter_.addOdometry(T_odom_base);
  if (!filter_.valid()) return;
  const auto e = estimate(utime);
  rt_.bus().publish(p().pose_channel, toPoseMsg(e));
  rt_.bus().publish(p().correction_channel, toCorrectionMsg(e));
}

void ArucoNode::onInitialPose(const cairn::pose2_stamped_t& msg) {
  const auto& s = p().initial_sigma_xyyaw;
  if (!filter_.reset(Pose2(msg.x_m, msg.y_m, msg.yaw_rad), initialCovariance(msg, Eigen::Vector3d(s[0], s[1], s[2])))) {
    ++rejected_initial_poses_;
    rt_.bus().countDropped(p().initial_pose_channel, "not finite, or no odometry yet");
    return;
  }
  spdlog::info("localizer: initial pose ({:.3f}, {:.3f}, {:.3f})", msg.x_m, msg.y_m, msg.yaw_rad);
  publishStatus();
}

localization::LocalizationEstimate ArucoNode::estimate(Utime utime) const {
  localization::LocalizationEstimate e;
  e.utime = utime;
  e.stale = last_used_utime_ == 0 || utime - last_used_utime_ > secondsToUtime(p().stale_after_s);
  if (withOdometry()) {
    e.valid = filter_.valid();
    if (!e.valid) return e;
    e.T_map_base = filter_.T_map_base();
    e.covariance = filter_.covariance();
    e.T_map_odom = filter_.T_map_odom();
    return e;
  }
  e.valid = last_used_utime_ != 0;
  e.T_map_base = last_marker_pose_.T_field_base;
  e.covariance = last_marker_pose_.covariance;
  e.T_map_odom = e.T_map_base;  // no odometry: the odom frame is the base
  return e;
}

localization::LocalizerStatus ArucoNode::status() const {
  localization::LocalizerStatus s;
  const auto e = estimate(newest_utime_);
  const double position_var = e.covariance.topLeftCorner<2, 2>().trace();
  if (!e.valid) {
    s.state = localization::LocalizerState::kUninitialized;
  } else if (position_var > p().lost_std_m * p().lost_std_m || (!withOdometry() && e.stale)) {
    s.state = localization::LocalizerState::kLost;
  } else {
    s.state = localization::LocalizerState::kTracking;
  }
  s.lost = s.state != localization::LocalizerState::kTracking;
  s.num_scans = static_cast<int>(frames_);
  s.num_updates = static_cast<int>(used_poses_);
  s.num_bad_scans = static_cast<int>(without_pose_);
  s.num_rejected_initial_poses = static_cast<int>(rejected_initial_poses_);
  s.num_recoveries = static_cast<int>(filter_.resets());
  s.last_problem = last_status_ == "ok" ? "" : last_status_;
  return s;
}

void ArucoNode::publishStatus() {
  const Utime now = rt_.now();
  const auto s = status();
  const std::string state = localization::toString(s.state);
  rt_.bus().publish(p().status_channel, toStatusMsg(now, "aruco", state, s, estimate(newest_utime_)));
  last_state_ = state;
  cairn::marker_localizer_status_t m;
  m.utime = now;
  m.method = localizer_->name();
  m.last_status = last_status_;
  m.frames = frames_;
  m.poses_published = used_poses_;
  m.frames_without_pose = without_pose_;
  m.markers_used = used_;
  m.markers_unknown_id = unknown_;
  m.markers_grazing = grazing_;
  m.markers_outlier = outliers_;
  m.jumps_rejected = withOdometry() ? filter_.rejected() : gate_.rejected();
  rt_.bus().publish(p().marker_status_channel, m);
  rt_.setState(summary());
}

std::string ArucoNode::summary() const {
  return "aruco " + localizer_->name() + " " + localization::toString(status().state) + ": " +
         std::to_string(used_poses_) + "/" + std::to_string(frames_) + " frames used, " +
         std::to_string(withOdometry() ? filter_.rejected() : gate_.rejected()) + " jumps rejected, " +
         std::to_string(filter_.resets()) + " restarts, last " + last_status_;
}

}  // namespace

void attachArucoLocalizer(bus::Runtime& rt, const ArucoLocalizerProcessOptions& options) {
  auto node = std::make_shared<ArucoNode>(rt, options);
  node->subscribe(node);
  rt.every(1.0, [node] { node->publishStatus(); });
  rt.onShutdown([node] {
    node->publishStatus();
    spdlog::info("localizer: {}", node->summary());
  });
}

}  // namespace cairn::localizer
