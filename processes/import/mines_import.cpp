// Mines .dat -> LIDAR_SCAN and WHEEL_TICKS. Rig from BreezySLAM's examples/mines.py:
// Hokuyo URG-04LX, 682 beams over 240 degrees, 4 m; lidar 145 mm ahead of the axle;
// 2000 ticks per wheel revolution.

#include "cairn/wheel_ticks_t.hpp"
#include "core/angles.h"
#include "importers.h"
#include "io/mines_reader.h"
#include "to_msg.h"

namespace cairn::import {
namespace {

constexpr double kFovRad = degToRad(240.0);
constexpr float kRangeMinM = 0.02f;  // 0 mm is the no-return code
constexpr float kRangeMaxM = 4.0f;
constexpr double kLidarOffsetM = 0.145;
constexpr int32_t kTicksPerRevolution = 2000;

void addRecord(const io::MinesRecord& record, ImportSink& sink, const std::string& where) {
  std::vector<double> ranges_m(record.ranges_mm.size());
  for (size_t i = 0; i < ranges_m.size(); ++i) ranges_m[i] = record.ranges_mm[i] * 1e-3;
  if (const std::string problem = implausibleRanges(ranges_m); !problem.empty()) {
    return sink.dropImplausible("LIDAR_SCAN", where, problem);
  }
  const double step = kFovRad / static_cast<double>(ranges_m.size() - 1);
  sink.add("LIDAR_SCAN", makeScan(record.utime, "laser", ranges_m, -kFovRad / 2, step, kRangeMinM, kRangeMaxM), where);

  cairn::wheel_ticks_t ticks{};
  ticks.utime = record.utime;
  ticks.left_ticks = record.left_ticks;
  ticks.right_ticks = record.right_ticks;
  ticks.ticks_per_revolution = kTicksPerRevolution;
  sink.add("WHEEL_TICKS", ticks, where);
}

}  // namespace

void importMines(const std::string& path, const ImportSettings& settings, ImportSink& sink, Progress& progress) {
  io::MinesReader reader(path);
  while (auto record = reader.next()) {
    addRecord(*record, sink, io::atLine(path, reader.lineNumber()));
    progress.update(reader.bytesRead());
  }
  sink.skips().merge(reader.skips());
  sink.setMount(mountMsg("base_link", "laser", settings.T_base_laser.value_or(Pose2(kLidarOffsetM, 0.0, 0.0))));
}

}  // namespace cairn::import
