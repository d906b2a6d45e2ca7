// Decoding a map state: every field checked for type, size, range and order before use.

#include <algorithm>
#include <cmath>
#include <cstring>

#include <msgpack.hpp>

#include "core/angles.h"
#include "core/options.h"
#include "mapping/map_state.h"

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "map state blobs are little-endian float32");

namespace cairn::mapping {
namespace {

constexpr int kMaxGridSide = 100'000;
// Positions beyond this would overflow int cell indices at the finest grid resolution.
constexpr double kMaxCoordinate_m = 1e6;

// Reads the object tree, tracking where it is for the error message.
class Reader {
 public:
  explicit Reader(std::string name) : name_(std::move(name)) {}

  [[noreturn]] void fail(const std::string& what, const std::string& problem) const {
    throw MapStateError(name_ + ": " + (what.empty() ? "" : what + ": ") + problem);
  }

  const msgpack::object& key(const msgpack::object& map, const char* k) const {
    if (map.type != msgpack::type::MAP) fail("body", "expected a map");
    for (uint32_t i = 0; i < map.via.map.size; ++i) {
      const msgpack::object& name = map.via.map.ptr[i].key;
      if (name.type == msgpack::type::STR && name.via.str.size == std::strlen(k) &&
          std::memcmp(name.via.str.ptr, k, name.via.str.size) == 0) {
        return map.via.map.ptr[i].val;
      }
    }
    fail("body", std::string("missing key '") + k + "'");
  }

  const msgpack::object_array& array(const msgpack::object& o, const std::string& what, int size = -1) const {
    if (o.type != msgpack::type::ARRAY) fail(what, "expected an array");
    if (size >= 0 && o.via.array.size != static_cast<uint32_t>(size)) {
      fail(what, "expected " + std::to_string(size) + " elements, got " + std::to_string(o.via.array.size));
    }
    return o.via.array;
  }

  double number(const msgpack::object& o, const std::string& what) const {
    double value = 0.0;
    if (o.type == msgpack::type::FLOAT64 || o.type == msgpack::type::FLOAT32) value = o.via.f64;
    else if (o.type == msgpack::type::POSITIVE_INTEGER) value = static_cast<double>(o.via.u64);
    else if (o.type == msgpack::type::NEGATIVE_INTEGER) value = static_cast<double>(o.via.i64);
    else fail(what, "expected a number");
    if (!std::isfinite(value)) fail(what, "not a finite number");
    return value;
  }

  int64_t integer(const msgpack::object& o, const std::string& what, int64_t lo, int64_t hi) const {
    int64_t value = 0;
    if (o.type == msgpack::type::POSITIVE_INTEGER && o.via.u64 <= static_cast<uint64_t>(INT64_MAX)) {
      value = static_cast<int64_t>(o.via.u64);
    } else if (o.type == msgpack::type::NEGATIVE_INTEGER) {
      value = o.via.i64;
    } else {
      fail(what, "expected an integer");
    }
    if (value < lo || value > hi) {
      fail(what, "value " + std::to_string(value) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    return value;
  }
  int index(const msgpack::object& o, const std::string& what, size_t count) const {
    return static_cast<int>(integer(o, what, 0, static_cast<int64_t>(count) - 1));
  }
  int count(const msgpack::object& o, const std::string& what) const {
    return static_cast<int>(integer(o, what, 0, INT32_MAX));
  }
  Utime utime(const msgpack::object& o, const std::string& what) const { return integer(o, what, INT64_MIN, INT64_MAX); }

  bool boolean(const msgpack::object& o, const std::string& what) const {
    if (o.type != msgpack::type::BOOLEAN) fail(what, "expected a boolean");
    return o.via.boolean;
  }

  std::string string(const msgpack::object& o, const std::string& what) const {
    if (o.type != msgpack::type::STR) fail(what, "expected a string");
    return std::string(o.via.str.ptr, o.via.str.size);
  }

  double coordinate(const msgpack::object& o, const std::string& what) const {
    const double value = number(o, what);
    if (std::abs(value) > kMaxCoordinate_m) fail(what, std::to_string(value) + " m is too far out");
    return value;
  }

  Pose2 pose(const msgpack::object& o, const std::string& what) const {
    const auto& a = array(o, what, 3);
    const double yaw = number(a.ptr[2], what + ".yaw");
    if (std::abs(yaw) > kPi) fail(what, "yaw " + std::to_string(yaw) + " is outside [-pi, pi]");
    return Pose2::fromWrapped(coordinate(a.ptr[0], what + ".x"), coordinate(a.ptr[1], what + ".y"), yaw);
  }

  std::vector<float> floats(const msgpack::object& o, const std::string& what) const {
    if (o.type != msgpack::type::BIN) fail(what, "expected a binary blob");
    if (o.via.bin.size % sizeof(float) != 0) fail(what, "blob size is not a multiple of 4 bytes");
    std::vector<float> values(o.via.bin.size / sizeof(float));
    if (!values.empty()) std::memcpy(values.data(), o.via.bin.ptr, o.via.bin.size);
    for (float v : values) {
      if (!std::isfinite(v)) fail(what, "not a finite number");
    }
    return values;
  }

  // x y pairs (float32), each within kMaxCoordinate_m.
  PointCloud points(const msgpack::object& o, const std::string& what) const {
    const std::vector<float> xy = floats(o, what);
    if (xy.size() % 2 != 0) fail(what, "an odd number of coordinates");
    PointCloud result;
    result.reserve(xy.size() / 2);
    for (size_t k = 0; k < xy.size(); k += 2) {
      if (std::abs(xy[k]) > kMaxCoordinate_m || std::abs(xy[k + 1]) > kMaxCoordinate_m) fail(what, "a point too far out");
      result.emplace_back(xy[k], xy[k + 1]);
    }
    return result;
  }

  template <class F> void each(const msgpack::object& body, const char* k, int fields, F read_one) const {
    const auto& records = array(key(body, k), k);
    for (uint32_t i = 0; i < records.size; ++i) {
      const std::string what = std::string(k) + "[" + std::to_string(i) + "]";
      read_one(array(records.ptr[i], what, fields).ptr, what);
    }
  }

 private:
  std::string name_;
};

// Records read in file order; their indices are checked against what was read before.
void readSubmaps(const Reader& r, const msgpack::object& body, const GraphSlamOptions& options, MapState* state) {
  const ProbabilityGridOptions& grid_options = options.local_slam.submaps.grid;
  const int max_range_data = 2 * options.local_slam.submaps.num_range_data;
  r.each(body, "submaps", 10, [&](const msgpack::object* f, const std::string& what) {
    const Pose2 T_local_submap = r.pose(f[0], what + ".T_local_submap");
    const Pose2 T_global_submap = r.pose(f[1], what + ".T_global_submap");
    const int num_range_data = static_cast<int>(r.integer(f[2], what + ".num_range_data", 0, max_range_data));
    const bool finished = r.boolean(f[3], what + ".finished");
    if (r.number(f[4], what + ".resolution_m") != grid_options.resolution_m) {
      r.fail(what + ".resolution_m", "differs from the options' submaps.grid.resolution_m");
    }
    const Eigen::Vector2d origin(r.coordinate(f[5], what + ".origin_x_m"), r.coordinate(f[6], what + ".origin_y_m"));
    const int width = static_cast<int>(r.integer(f[7], what + ".width", 1, kMaxGridSide));
    const int height = static_cast<int>(r.integer(f[8], what + ".height", 1, kMaxGridSide));
    std::vector<float> cells = r.floats(f[9], what + ".cells");
    if (cells.size() != static_cast<size_t>(width) * static_cast<size_t>(height)) {
      r.fail(what + ".cells", std::to_string(cells.size()) + " cells for " + std::to_string(width) + " x " +
                                  std::to_string(height));
    }
    const auto lo = static_cast<float>(grid_options.min_probability);
    const auto hi = static_cast<float>(grid_options.max_probability);
    for (float p : cells) {
      if (p != 0.f && (p < lo || p > hi)) r.fail(what + ".cells", "a probability outside the options' range");
    }
    const int id = static_cast<int>(state->pose_graph.submaps.size());
    ProbabilityGrid grid(grid_options, origin, width, height, std::move(cells), !finished);
    state->pose_graph.submaps.push_back(
        {std::make_shared<const Submap>(id, T_local_submap, std::move(grid), num_range_data, finished), T_global_submap});
  });
}

void readGraph(const Reader& r, const msgpack::object& body, MapState* state) {
  PoseGraphState& graph = state->pose_graph;
  const size_t num_submaps = graph.submaps.size();
  r.each(body, "nodes", 6, [&](const msgpack::object* f, const std::string& what) {
    NodeData node;
    node.utime = r.utime(f[0], what + ".utime");
    if (!graph.nodes.empty() && node.utime < graph.nodes.back().utime) r.fail(what + ".utime", "older than the node before");
    node.T_local_node = r.pose(f[1], what + ".T_local_node");
    node.T_global_node = r.pose(f[2], what + ".T_global_node");
    const auto& ids = r.array(f[3], what + ".submaps");
    if (ids.size == 0) r.fail(what + ".submaps", "a node in no submap");
    for (uint32_t k = 0; k < ids.size; ++k) node.submaps.push_back(r.index(ids.ptr[k], what + ".submaps", num_submaps));
    node.points_node = r.points(f[4], what + ".points");
    if (f[5].type != msgpack::type::NIL) {
      if (graph.nodes.empty()) r.fail(what + ".T_previous_node", "the first node has no node before");
      node.T_previous_node = r.pose(f[5], what + ".T_previous_node");
    }
    graph.nodes.push_back(std::move(node));
  });
  r.each(body, "constraints", 6, [&](const msgpack::object* f, const std::string& what) {
    ConstraintData c;
    c.submap = r.index(f[0], what + ".submap", num_submaps);
    c.node = r.index(f[1], what + ".node", graph.nodes.size());
    c.T_submap_node = r.pose(f[2], what + ".T_submap_node");
    c.loop_closure = r.boolean(f[3], what + ".loop_closure");
    if (r.number(f[4], what + ".translation_weight") < 0.0 || r.number(f[5], what + ".rotation_weight") < 0.0) {
      r.fail(what, "a negative weight");
    }
    graph.constraints.push_back(c);
  });
  r.each(body, "samplers", 3, [&](const msgpack::object* f, const std::string& what) {
    SubmapSamplerCounts s;
    s.submap = r.index(f[0], what + ".submap", num_submaps);
    if (!graph.samplers.empty() && s.submap <= graph.samplers.back().submap) r.fail(what, "submap ids not increasing");
    s.num_pulses = r.integer(f[1], what + ".num_pulses", 0, INT64_MAX);
    s.num_samples = r.integer(f[2], what + ".num_samples", 0, s.num_pulses);
    graph.samplers.push_back(s);
  });
  graph.T_global_local = r.pose(r.key(body, "T_global_local"), "T_global_local");
  graph.nodes_since_optimization = r.count(r.key(body, "nodes_since_optimization"), "nodes_since_optimization");
  graph.num_optimizations = r.count(r.key(body, "num_optimizations"), "num_optimizations");
  graph.num_loop_closure_searches = r.count(r.key(body, "num_loop_closure_searches"), "num_loop_closure_searches");
  graph.num_loop_closures_dropped = r.count(r.key(body, "num_loop_closures_dropped"), "num_loop_closures_dropped");
  graph.last_optimization_s = r.number(r.key(body, "last_optimization_s"), "last_optimization_s");
  const auto& trimmed = r.array(r.key(body, "trimmed_submaps"), "trimmed_submaps");
  std::vector<bool> is_trimmed(num_submaps, false);
  for (uint32_t k = 0; k < trimmed.size; ++k) {
    const int id = r.index(trimmed.ptr[k], "trimmed_submaps", num_submaps);
    if (is_trimmed[static_cast<size_t>(id)]) r.fail("trimmed_submaps", "submap " + std::to_string(id) + " twice");
    if (!graph.submaps[static_cast<size_t>(id)].submap->finished()) r.fail("trimmed_submaps", "an unfinished submap");
    is_trimmed[static_cast<size_t>(id)] = true;
    graph.trimmed_submaps.push_back(id);
  }
  const auto node_trimmed = [&](const NodeData& node) {
    return !graph.trimmed_submaps.empty() &&
           std::all_of(node.submaps.begin(), node.submaps.end(), [&](int s) { return is_trimmed[static_cast<size_t>(s)]; });
  };
  for (const ConstraintData& c : graph.constraints) {
    if (is_trimmed[static_cast<size_t>(c.submap)] || node_trimmed(graph.nodes[static_cast<size_t>(c.node)])) {
      r.fail("constraints", "a constraint on a trimmed submap or node");
    }
  }
  graph.trimmer_finished_submaps = static_cast<int>(
      r.integer(r.key(body, "trimmer_finished_submaps"), "trimmer_finished_submaps", 0, static_cast<int64_t>(num_submaps)));
}

// Local SLAM matches against and inserts into the newest submaps: they must be the active
// ones, and no other submap may be unfinished.
void readLocalSlam(const Reader& r, const msgpack::object& body, MapState* state) {
  const auto& submaps = state->pose_graph.submaps;
  const auto& ids = r.array(r.key(body, "active_submaps"), "active_submaps");
  if (ids.size > 2 || (ids.size == 0) != submaps.empty()) r.fail("active_submaps", "expected one or two (none without submaps)");
  for (uint32_t k = 0; k < ids.size; ++k) {
    const int id = r.index(ids.ptr[k], "active_submaps", submaps.size());
    if (id != static_cast<int>(submaps.size() - ids.size + k)) r.fail("active_submaps", "not the newest submaps");
    state->local_slam.active_submaps.push_back(id);
  }
  // As ActiveSubmaps fills them: a submap is finished exactly when it holds 2 N scans, the
  // newer active one holds N fewer than the older, and only active ones are unfinished.
  const int n = state->options.local_slam.submaps.num_range_data;
  for (size_t s = 0; s < submaps.size(); ++s) {
    const Submap& submap = *submaps[s].submap;
    const std::string what = "submaps[" + std::to_string(s) + "]";
    if (submap.finished() != (submap.numRangeData() == 2 * n)) r.fail(what, "finished flag disagrees with its scan count");
    if (!submap.finished() && s + ids.size < submaps.size()) r.fail(what, "unfinished but not active");
  }
  if (ids.size == 2 && submaps[submaps.size() - 2].submap->numRangeData() != submaps.back().submap->numRangeData() + n) {
    r.fail("active_submaps", "scan counts do not differ by submaps.num_range_data");
  }
  if (ids.size == 1 && (submaps.size() != 1 || submaps[0].submap->numRangeData() > n)) {
    r.fail("active_submaps", "one active submap only while the first is filling");
  }
  const auto* f = r.array(r.key(body, "motion_filter"), "motion_filter", 5).ptr;
  MotionFilterState& filter = state->local_slam.motion_filter;
  filter.has_last = r.boolean(f[0], "motion_filter.has_last");
  filter.last_utime = r.utime(f[1], "motion_filter.last_utime");
  filter.last_pose = r.pose(f[2], "motion_filter.last_pose");
  filter.num_total = r.count(f[4], "motion_filter.num_total");
  filter.num_passed = static_cast<int>(r.integer(f[3], "motion_filter.num_passed", 0, filter.num_total));
  const msgpack::object& last = r.key(body, "last_node_scan");
  if (last.type != msgpack::type::NIL) {
    const auto* l = r.array(last, "last_node_scan", 2).ptr;
    NodeScan scan;
    scan.T_local_node = r.pose(l[0], "last_node_scan.T_local_node");
    scan.returns = r.points(l[1], "last_node_scan.returns");
    state->local_slam.last_node = std::move(scan);
  }
}

void readRecords(const Reader& r, const msgpack::object& body, MapState* state) {
  r.each(body, "odometry", 2, [&](const msgpack::object* f, const std::string& what) {
    const Utime utime = r.utime(f[0], what + ".utime");
    if (!state->odometry.empty() && utime <= state->odometry.back().first) r.fail(what, "stamp not after the one before");
    state->odometry.emplace_back(utime, r.pose(f[1], what + ".pose"));
  });
  const size_t num_nodes = state->pose_graph.nodes.size();
  r.each(body, "scans", 3, [&](const msgpack::object* f, const std::string& what) {
    ScanData scan;
    scan.utime = r.utime(f[0], what + ".utime");
    if (!state->scans.empty() && scan.utime <= state->scans.back().utime) r.fail(what, "stamp not after the one before");
    scan.T_local_base = r.pose(f[1], what + ".T_local_base");
    scan.nearest_node = static_cast<int>(r.integer(f[2], what + ".nearest_node", -1, static_cast<int64_t>(num_nodes) - 1));
    if (!state->scans.empty() && scan.nearest_node < state->scans.back().nearest_node) r.fail(what, "nearest node goes back");
    state->scans.push_back(scan);
  });
  if (num_nodes > 0 && (state->scans.empty() || state->scans.back().nearest_node < 0)) {
    r.fail("scans", "nodes without the scans that made them");
  }
  state->num_dropped_scans = r.count(r.key(body, "num_dropped_scans"), "num_dropped_scans");
  state->num_scans_without_odometry =
      static_cast<int>(r.integer(r.key(body, "num_scans_without_odometry"), "num_scans_without_odometry", 0,
                                 static_cast<int64_t>(state->scans.size())));
  const msgpack::object& last = r.key(body, "last_odometry_at_scan");
  if (last.type != msgpack::type::NIL) state->last_odometry_at_scan = r.pose(last, "last_odometry_at_scan");
}
}  // namespace

MapState decodeMapState(const std::string& bytes, const std::string& name) {
  const Reader r(name);
  msgpack::object_handle handle;
  size_t offset = 0;
  try {
    // Limits from the input size: a corrupt length can never ask for more elements than bytes.
    const msgpack::unpack_limit limit(bytes.size(), bytes.size() / 2, bytes.size(), bytes.size(), bytes.size(), 8);
    const auto reference = [](msgpack::type::object_type, size_t, void*) { return true; };  // bins stay in `bytes`
    handle = msgpack::unpack(bytes.data(), bytes.size(), offset, reference, nullptr, limit);
  } catch (const std::exception& e) {
    r.fail("", std::string("not a readable map state (truncated or corrupt msgpack: ") + e.what() + ")");
  }
  const msgpack::object& top = handle.get();
  if (top.type != msgpack::type::ARRAY || top.via.array.size != 3 || top.via.array.ptr[0].type != msgpack::type::STR ||
      r.string(top.via.array.ptr[0], "magic") != kMapStateMagic) {
    r.fail("", "not a cairn map state (no CAIRN_MAP_STATE magic)");
  }
  const auto version = r.integer(top.via.array.ptr[1], "version", INT64_MIN, INT64_MAX);
  if (version != kMapStateVersion) {
    r.fail("", "format version " + std::to_string(version) + ", this build reads version " + std::to_string(kMapStateVersion) +
                   " (map the log again with this build to save a state it can read)");
  }
  if (offset != bytes.size()) r.fail("", std::to_string(bytes.size() - offset) + " bytes after the end of the state");
  const msgpack::object& body = top.via.array.ptr[2];
  MapState state;
  try {
    state.options = options::loadString<GraphSlamOptions>(r.string(r.key(body, "options_yaml"), "options_yaml"),
                                                          name + " (options_yaml)");
  } catch (const options::Error& e) {
    r.fail("options_yaml", e.what());
  }
  readSubmaps(r, body, state.options, &state);
  readGraph(r, body, &state);
  readLocalSlam(r, body, &state);
  readRecords(r, body, &state);
  return state;
}

}  // namespace cairn::mapping
