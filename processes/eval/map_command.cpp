#include "map_command.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include "core/options.h"
#include "eval/map_cells.h"
#include "io/map_server.h"
#include "map_report.h"
#include "report.h"
#include "sim/sim_options.h"
#include "sim/simulator.h"
#include "world_map.h"

namespace cairn::evaltool {
namespace {

constexpr const char* kDescription =
    "occupancy map quality. Without ground truth: walls (lines fitted to occupied cells: OpenCV Hough proposals, "
    "total least squares), straightness (RMS over every wall cell of its distance to its wall's line), parallelism "
    "(angle between the lines of neighbouring opposite walls with free space between, more than --max-blur-m and at "
    "most --max-opposite-m apart), blurred share (wall cells on doubled walls: neighbouring parallel lines "
    "--min-blur-cells cells to --max-blur-m apart with free cells between them, a surface seen twice; the faces of a "
    "real wall have unknown between). With --ground-truth or --sim-config: occupied-cell precision (map cells with a "
    "truth wall within the tolerance), recall (truth cells with a map wall within it), observed recall (recall over "
    "truth cells near a known map cell) and F1, and the slope error (angle between each map wall and the truth wall "
    "it lies on, length-weighted RMS). Map cells >= 65% are occupied, <= 19% free (map_server's thresholds).";

struct Truth {
  core::GridMap grid;
  Pose2 T_gt_map;
  std::string source;
};

Truth loadTruth(const MapCommand& c, const core::GridMap& map) {
  Truth truth;
  if (!c.ground_truth.empty()) {
    truth.grid = io::readMapServer(c.ground_truth);
    truth.source = c.ground_truth;
  } else {
    const auto options = options::loadFile<sim::SimOptions>(c.sim_config);
    const auto world = sim::loadWorld(options.world);
    const auto& start = options.initial_pose_xyyaw;
    // The raster must stay within what the map reader accepts of a file (100 M cells).
    const auto [lo, hi] = world->bounds();
    const double cells = ((hi.x() - lo.x()) / map.resolution_m + 40) * ((hi.y() - lo.y()) / map.resolution_m + 40);
    if (!(cells <= 1e8)) {
      throw std::runtime_error(c.sim_config + ": its world at the map's " + std::to_string(map.resolution_m) +
                               " m resolution would exceed 100 M cells");
    }
    // The world as the localizer's tests see it, at the map's resolution.
    truth.grid = localizer::worldMap(*world, Eigen::Vector2d(start.x, start.y), map.resolution_m);
    // cairn-mapper's map frame is the robot's pose at its first scan: on a cairn-sim log, the start.
    truth.T_gt_map = Pose2(start.x, start.y, start.yaw);
    truth.source = "world of " + c.sim_config;
  }
  if (c.T_gt_map.size() == 3) truth.T_gt_map = Pose2(c.T_gt_map[0], c.T_gt_map[1], c.T_gt_map[2] * M_PI / 180);
  return truth;
}

size_t occupiedCells(const core::GridMap& grid) {
  size_t n = 0;
  for (const int8_t cell : grid.cells) n += eval::isOccupiedCell(cell);
  return n;
}

}  // namespace

CLI::App* addMapCommand(CLI::App& app, MapCommand* c) {
  auto* sub = app.add_subcommand("map", kDescription);
  sub->add_option("--map", c->map, "map_server YAML of the map under test (PGM beside it)")->required()->check(CLI::ExistingFile);
  auto* gt = sub->add_option("--ground-truth", c->ground_truth, "map_server YAML of the true map, in a frame --T-gt-map relates")
                 ->check(CLI::ExistingFile);
  sub->add_option("--sim-config", c->sim_config,
                  "cairn-sim config whose world (rasterised at the map's resolution) is the truth; the map's frame "
                  "defaults to the config's initial pose (where cairn-mapper's map frame starts)")
      ->check(CLI::ExistingFile)
      ->excludes(gt);
  sub->add_option("--T-gt-map", c->T_gt_map, "X Y YAW_DEG: the map's frame in the truth's (default identity)")->expected(3);
  auto& o = c->options;
  sub->add_option("--tolerance-cells", o.tolerance_cells, "precision/recall distance tolerance, in cells of the coarser map");
  sub->add_option("--min-wall-m", o.walls.min_length_m, "shortest wall (m)");
  sub->add_option("--wall-band-cells", o.walls.band_cells, "half-width of a wall's strip about its line (cells)");
  sub->add_option("--max-gap-cells", o.walls.max_gap_cells, "a wider gap along a line ends a wall (cells)");
  sub->add_option("--max-angle-deg", o.pairs.max_angle_deg, "walls within this angle are parallel (deg)");
  sub->add_option("--min-blur-cells", o.pairs.min_blur_cells, "closer parallel lines are one wall (cells)");
  sub->add_option("--max-blur-m", o.pairs.max_blur_m, "farthest apart a doubled wall's lines lie (m)");
  sub->add_option("--max-opposite-m", o.pairs.max_opposite_m, "farthest apart opposite walls lie (m)");
  sub->add_flag("--json", c->json, "print JSON instead of text");
  return sub;
}

int runMapCommand(const MapCommand& c) {
  std::string error;
  if (!c.options.isValid(&error)) throw std::invalid_argument("cairn-eval map: " + error);
  if (!c.T_gt_map.empty() && c.ground_truth.empty() && c.sim_config.empty()) {
    throw std::invalid_argument("cairn-eval map: --T-gt-map needs --ground-truth or --sim-config");
  }
  for (const double v : c.T_gt_map) {
    if (!(std::abs(v) < 1e6)) throw std::invalid_argument("cairn-eval map: --T-gt-map values must be finite and below 1e6");
  }
  const core::GridMap map = io::readMapServer(c.map);
  if (occupiedCells(map) == 0) throw std::runtime_error(c.map + ": no occupied cells, nothing to score");
  std::optional<Truth> truth;
  if (!c.ground_truth.empty() || !c.sim_config.empty()) {
    truth = loadTruth(c, map);
    if (occupiedCells(truth->grid) == 0) throw std::runtime_error(truth->source + ": no occupied cells, nothing to score against");
  }
  const Pose2 T_gt_map = truth ? truth->T_gt_map : Pose2();
  const auto quality = eval::evaluateMap(map, truth ? &truth->grid : nullptr, T_gt_map, c.options);
  if (!truth && quality.map.walls == 0) throw std::runtime_error(c.map + ": no walls found, no metric without ground truth");
  if (quality.match && quality.match->precision() < 0.5) {
    spdlog::warn("precision {:.3f}: are the maps in one frame? (--T-gt-map)", quality.match->precision());
  }
  MapReportHeader header{c.map, map, truth ? truth->source : "", truth ? &truth->grid : nullptr, T_gt_map};
  auto json = toJson(header, c.options, quality);
  checkFinite(json);
  std::puts(c.json ? json.dump(2).c_str() : toText(header, quality).c_str());
  return 0;
}

}  // namespace cairn::evaltool
