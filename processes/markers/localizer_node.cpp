#include "localizer_node.h"

#include <filesystem>

#include "cairn/marker_localizer_status_t.hpp"
#include "marker_messages.h"

namespace cairn::markers {

LocalizerNode::LocalizerNode(bus::Runtime& rt, LocalizerProcessOptions options)
    : rt_(rt),
      options_(std::move(options)),
      setup_(makeSetup(options_.setup, rt.flags().config_path)),
      gate_(options_.gate) {
  if (options_.mlp_model.empty()) {
    localizer_ = std::make_unique<AnalyticalLocalizer>(*setup_.layout, *setup_.camera, options_.analytical);
  } else {
    std::filesystem::path prefix(options_.mlp_model);
    if (prefix.is_relative()) prefix = std::filesystem::path(rt.flags().config_path).parent_path() / prefix;
    model_ = std::make_unique<MlpModel>(*setup_.layout, options_.mlp);
    try {
      model_->load(prefix.string());
    } catch (const std::exception& e) {
      throw options::Error(rt.flags().config_path + ": mlp_model: " + e.what());
    }
    localizer_ = std::make_unique<MlpLocalizer>(*setup_.layout, *model_, options_.analytical);
  }
  rt_.bus().subscribe<cairn::camera_markers_t>(options_.markers_in,
                                               [this](const cairn::camera_markers_t& msg) { onMarkers(msg); });
}

void LocalizerNode::onMarkers(const cairn::camera_markers_t& msg) {
  ++frames_;
  std::string reason;
  const auto markers = fromMarkersMsg(msg, &reason);
  if (!markers) {
    rt_.bus().countDropped(options_.markers_in, reason);
    last_status_ = "bad_message";
    ++without_pose_;
    return;
  }
  const LocalizationResult result = localizer_->localize(*markers);
  used_ += result.used;
  unknown_ += result.unknown_id;
  grazing_ += result.grazing;
  outliers_ += result.outliers;
  last_status_ = toString(result.status);
  if (!result.ok()) {
    ++without_pose_;
    return;
  }
  if (!gate_.accept(msg.image_utime, result.T_field_base)) {
    last_status_ = "jump_rejected";
    ++without_pose_;
    return;
  }
  ++published_;
  rt_.bus().publish(options_.pose_out, toPoseMsg(msg.image_utime, result, options_.frame_id, options_.child_frame_id));
}

void LocalizerNode::publishStatus() {
  cairn::marker_localizer_status_t status;
  status.utime = rt_.now();
  status.method = localizer_->name();
  status.last_status = last_status_;
  status.frames = frames_;
  status.poses_published = published_;
  status.frames_without_pose = without_pose_;
  status.markers_used = used_;
  status.markers_unknown_id = unknown_;
  status.markers_grazing = grazing_;
  status.markers_outlier = outliers_;
  status.jumps_rejected = gate_.rejected();
  rt_.bus().publish(options_.status_out, status);
  rt_.setState(localizer_->name() + ": " + std::to_string(published_) + "/" + std::to_string(frames_) +
               " frames with a pose, last " + last_status_);
}

}  // namespace cairn::markers
