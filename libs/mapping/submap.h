#pragma once

#include <memory>
#include <vector>

#include "core/pose2.h"
#include "mapping/probability_grid.h"
#include "mapping/range_data.h"

namespace cairn::mapping {

struct SubmapOptions {
  int num_range_data = 90;
  bool insert_free_space = true;
  ProbabilityGridOptions grid;
  template <class V> void visit(V& v) {
    v("num_range_data", num_range_data, options::AtLeast(1));
    v("insert_free_space", insert_free_space);
    v("grid", grid);
  }
};

// A probability grid in its own frame, placed at T_local_submap (the position of its first
// scan, yaw 0 as Cartographer does). Once finished it never changes again, so other
// threads may read a finished submap without locks.
class Submap {
 public:
  Submap(int id, const Pose2& T_local_submap, const ProbabilityGridOptions& grid_options);
  // A submap read back from a saved state.
  Submap(int id, const Pose2& T_local_submap, ProbabilityGrid grid, int num_range_data, bool finished);

  int id() const { return id_; }
  const Pose2& T_local_submap() const { return T_local_submap_; }
  const ProbabilityGrid& grid() const { return grid_; }
  int numRangeData() const { return num_range_data_; }
  bool finished() const { return finished_; }

  void insert(const RangeData& data_local, bool insert_free_space);
  // Crops the grid to its known cells: finished submaps are kept for the whole run.
  void finish();

 private:
  int id_;
  Pose2 T_local_submap_;
  ProbabilityGrid grid_;
  int num_range_data_ = 0;
  bool finished_ = false;
};

// Two overlapping submaps, as Cartographer keeps them: every scan goes into both; a new
// submap starts when the newer one holds num_range_data scans, and the older one is
// finished when it holds twice that. Scans are matched against the older one.
class ActiveSubmaps {
 public:
  explicit ActiveSubmaps(const SubmapOptions& options) : options_(options) {}
  // Active submaps read back from a saved state: `submaps` oldest first, `next_id` the id
  // the next new submap gets.
  ActiveSubmaps(const SubmapOptions& options, std::vector<std::shared_ptr<Submap>> submaps, int next_id)
      : options_(options), submaps_(std::move(submaps)), next_id_(next_id) {}
  int nextId() const { return next_id_; }

  // Inserts a scan in the local frame, started at T_local_base. Returns the submaps it went
  // into, oldest first.
  std::vector<std::shared_ptr<Submap>> insert(const RangeData& data_local);
  const std::vector<std::shared_ptr<Submap>>& submaps() const { return submaps_; }
  // The submap to match the next scan against; null before the first scan.
  const Submap* matchingSubmap() const { return submaps_.empty() ? nullptr : submaps_.front().get(); }

 private:
  void addSubmap(const Eigen::Vector2f& origin_local);

  SubmapOptions options_;
  std::vector<std::shared_ptr<Submap>> submaps_;
  int next_id_ = 0;
};

}  // namespace cairn::mapping
