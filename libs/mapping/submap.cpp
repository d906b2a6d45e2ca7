#include "mapping/submap.h"

#include "mapping/ray_casting.h"

namespace cairn::mapping {

Submap::Submap(int id, const Pose2& T_local_submap, const ProbabilityGridOptions& grid_options)
    : id_(id), T_local_submap_(T_local_submap), grid_(grid_options, Eigen::Vector2f::Zero()) {}

Submap::Submap(int id, const Pose2& T_local_submap, ProbabilityGrid grid, int num_range_data, bool finished)
    : id_(id), T_local_submap_(T_local_submap), grid_(std::move(grid)), num_range_data_(num_range_data),
      finished_(finished) {}

void Submap::insert(const RangeData& data_local, bool insert_free_space) {
  insertRangeData(transformRangeData(data_local, T_local_submap_.inverse()), insert_free_space, &grid_);
  ++num_range_data_;
}

void Submap::finish() {
  grid_.cropToKnown();
  finished_ = true;
}

std::vector<std::shared_ptr<Submap>> ActiveSubmaps::insert(const RangeData& data_local) {
  if (submaps_.empty() || submaps_.back()->numRangeData() == options_.num_range_data) {
    addSubmap(data_local.origin);
  }
  for (auto& submap : submaps_) submap->insert(data_local, options_.insert_free_space);
  if (submaps_.front()->numRangeData() == 2 * options_.num_range_data) submaps_.front()->finish();
  return submaps_;
}

void ActiveSubmaps::addSubmap(const Eigen::Vector2f& origin_local) {
  if (submaps_.size() >= 2) submaps_.erase(submaps_.begin());
  const Pose2 T_local_submap(origin_local.x(), origin_local.y(), 0.0);
  submaps_.push_back(std::make_shared<Submap>(next_id_++, T_local_submap, options_.grid));
}

}  // namespace cairn::mapping
