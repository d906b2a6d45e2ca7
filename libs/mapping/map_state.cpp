#include "mapping/map_state.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <msgpack.hpp>

#include "core/atomic_file.h"
#include "core/options.h"

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "map state blobs are little-endian float32");

namespace cairn::mapping {
// Encoding, files and rendering; decoding and its checks are in map_state_decode.cpp.
namespace {

// Body keys and record layouts (arrays, in this order):
//   options_yaml          the GraphSlamOptions as YAML
//   submaps               [T_local_submap, T_global_submap, num_range_data, finished, resolution_m,
//                          origin_x_m, origin_y_m, width, height, cells (bin, float32, 0 = unknown)]
//   nodes                 [utime, T_local_node, T_global_node, [submap ids], points (bin, float32 x y),
//                          T_previous_node (nil or pose)]
//   constraints           [submap, node, T_submap_node, loop_closure, translation_weight, rotation_weight]
//                         (weights as the optimiser applies them from the options; stored for tools)
//   samplers              [submap, num_pulses, num_samples]
//   T_global_local, nodes_since_optimization, num_optimizations, num_loop_closure_searches,
//   num_loop_closures_dropped,
//   last_optimization_s, trimmed_submaps [ids], trimmer_finished_submaps, active_submaps [ids], motion_filter [has_last, last_utime, last_pose,
//   num_passed, num_total], last_node_scan (nil or [T_local_node, returns (bin, float32 x y)]), odometry [[utime, pose]], scans [[utime, T_local_base, nearest_node]],
//   num_dropped_scans, num_scans_without_odometry, last_odometry_at_scan (nil or pose)
// A pose is [x_m, y_m, yaw_rad] with yaw in [-pi, pi].

using Packer = msgpack::packer<msgpack::sbuffer>;

void packPose(Packer& p, const Pose2& pose) {
  p.pack_array(3);
  p.pack_double(pose.x());
  p.pack_double(pose.y());
  p.pack_double(pose.yaw());
}

void packFloats(Packer& p, const float* data, size_t count) {
  p.pack_bin(static_cast<uint32_t>(count * sizeof(float)));
  p.pack_bin_body(reinterpret_cast<const char*>(data), static_cast<uint32_t>(count * sizeof(float)));
}

void packSubmap(Packer& p, const SubmapData& s) {
  const ProbabilityGrid& grid = s.submap->grid();
  p.pack_array(10);
  packPose(p, s.submap->T_local_submap());
  packPose(p, s.T_global_submap);
  p.pack(s.submap->numRangeData());
  p.pack(s.submap->finished());
  p.pack_double(grid.resolution());
  p.pack_double(grid.origin().x());
  p.pack_double(grid.origin().y());
  p.pack(grid.width());
  p.pack(grid.height());
  packFloats(p, grid.cells().data(), grid.cells().size());
}

void packNode(Packer& p, const NodeData& n) {
  p.pack_array(6);
  p.pack(n.utime);
  packPose(p, n.T_local_node);
  packPose(p, n.T_global_node);
  p.pack(n.submaps);
  packFloats(p, n.points_node.empty() ? nullptr : n.points_node.front().data(), 2 * n.points_node.size());
  if (n.T_previous_node) packPose(p, *n.T_previous_node);
  else p.pack_nil();
}

template <class T, class F> void packAll(Packer& p, const char* key, const std::vector<T>& records, F pack_one) {
  p.pack(key);
  p.pack_array(static_cast<uint32_t>(records.size()));
  for (const T& r : records) pack_one(p, r);
}

}  // namespace

std::string encodeMapState(const MapState& state) {
  msgpack::sbuffer buffer;
  Packer p(buffer);
  p.pack_array(3);
  p.pack(kMapStateMagic);
  p.pack(kMapStateVersion);
  p.pack_map(21);  // the keys below
  p.pack("options_yaml");
  p.pack(options::toYaml(state.options));
  const PoseGraphState& graph = state.pose_graph;
  packAll(p, "submaps", graph.submaps, packSubmap);
  packAll(p, "nodes", graph.nodes, packNode);
  const auto& builder = state.options.pose_graph.constraint_builder;
  packAll(p, "constraints", graph.constraints, [&](Packer& q, const ConstraintData& c) {
    q.pack_array(6);
    q.pack(c.submap);
    q.pack(c.node);
    packPose(q, c.T_submap_node);
    q.pack(c.loop_closure);
    q.pack_double(c.loop_closure ? builder.loop_closure_translation_weight : state.options.pose_graph.matcher_translation_weight);
    q.pack_double(c.loop_closure ? builder.loop_closure_rotation_weight : state.options.pose_graph.matcher_rotation_weight);
  });
  packAll(p, "samplers", graph.samplers, [](Packer& q, const SubmapSamplerCounts& s) {
    q.pack_array(3);
    q.pack(s.submap);
    q.pack(s.num_pulses);
    q.pack(s.num_samples);
  });
  p.pack("T_global_local");
  packPose(p, graph.T_global_local);
  p.pack("nodes_since_optimization");
  p.pack(graph.nodes_since_optimization);
  p.pack("num_optimizations");
  p.pack(graph.num_optimizations);
  p.pack("num_loop_closure_searches");
  p.pack(graph.num_loop_closure_searches);
  p.pack("num_loop_closures_dropped");
  p.pack(graph.num_loop_closures_dropped);
  p.pack("last_optimization_s");
  p.pack_double(graph.last_optimization_s);
  p.pack("trimmed_submaps");
  p.pack(graph.trimmed_submaps);
  p.pack("trimmer_finished_submaps");
  p.pack(graph.trimmer_finished_submaps);
  p.pack("active_submaps");
  p.pack(state.local_slam.active_submaps);
  const MotionFilterState& filter = state.local_slam.motion_filter;
  p.pack("motion_filter");
  p.pack_array(5);
  p.pack(filter.has_last);
  p.pack(filter.last_utime);
  packPose(p, filter.last_pose);
  p.pack(filter.num_passed);
  p.pack(filter.num_total);
  p.pack("last_node_scan");
  if (const auto& last = state.local_slam.last_node) {
    p.pack_array(2);
    packPose(p, last->T_local_node);
    packFloats(p, last->returns.empty() ? nullptr : last->returns.front().data(), 2 * last->returns.size());
  } else {
    p.pack_nil();
  }
  packAll(p, "odometry", state.odometry, [](Packer& q, const std::pair<Utime, Pose2>& sample) {
    q.pack_array(2);
    q.pack(sample.first);
    packPose(q, sample.second);
  });
  packAll(p, "scans", state.scans, [](Packer& q, const ScanData& scan) {
    q.pack_array(3);
    q.pack(scan.utime);
    packPose(q, scan.T_local_base);
    q.pack(scan.nearest_node);
  });
  p.pack("num_dropped_scans");
  p.pack(state.num_dropped_scans);
  p.pack("num_scans_without_odometry");
  p.pack(state.num_scans_without_odometry);
  p.pack("last_odometry_at_scan");
  if (state.last_odometry_at_scan) packPose(p, *state.last_odometry_at_scan);
  else p.pack_nil();
  return std::string(buffer.data(), buffer.size());
}

void saveMapState(const std::string& path, const MapState& state) {
  const std::string bytes = encodeMapState(state);
  try {
    writeFileAtomically(path, bytes);  // a crash mid-save leaves the previous state whole
  } catch (const std::runtime_error& e) {
    throw MapStateError(e.what());
  }
}

MapState loadMapState(const std::string& path) {
  std::error_code error;
  if (std::filesystem::exists(path, error) && !std::filesystem::is_regular_file(path, error)) {
    throw MapStateError(path + ": not a regular file");  // a device or FIFO could block or never end
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MapStateError(path + ": cannot open map state");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) throw MapStateError(path + ": read failed");
  return decodeMapState(bytes.str(), path);
}

bool isMapStateFile(const std::string& path) {
  msgpack::sbuffer prefix;
  Packer p(prefix);
  p.pack_array(3);
  p.pack(kMapStateMagic);
  std::ifstream in(path, std::ios::binary);
  std::string head(prefix.size(), '\0');
  return in.read(head.data(), static_cast<std::streamsize>(head.size())) &&
         std::memcmp(head.data(), prefix.data(), prefix.size()) == 0;
}

OccupancyGrid renderMapState(const MapState& state) {
  std::vector<std::shared_ptr<const Submap>> submaps;
  std::vector<Pose2> T_map_submap;
  for (const SubmapData& s : state.pose_graph.submaps) {
    submaps.push_back(s.submap);
    T_map_submap.push_back(s.T_global_submap);
  }
  return renderOccupancyGrid(submaps, T_map_submap, state.options.local_slam.submaps.grid.resolution_m);
}

std::vector<ConstraintRecord> constraintRecords(const MapState& state) {
  std::vector<ConstraintRecord> records;
  const PoseGraphState& graph = state.pose_graph;
  records.reserve(graph.constraints.size());
  for (const ConstraintData& c : graph.constraints) {
    const NodeData& node = graph.nodes[static_cast<size_t>(c.node)];
    const ProbabilityGrid& grid = graph.submaps[static_cast<size_t>(c.submap)].submap->grid();
    const double score = meanProbability(grid, node.points_node, c.T_submap_node);
    const Pose2 optimized = graph.submaps[static_cast<size_t>(c.submap)].T_global_submap.between(node.T_global_node);
    records.push_back({c.submap, c.node, node.utime, c.loop_closure, c.T_submap_node, score, optimized});
  }
  return records;
}

}  // namespace cairn::mapping
