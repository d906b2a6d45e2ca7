// cairn-mapper: graph SLAM over the bus, live or over a log:
//   cairn-mapper --config configs/mapper/intel.yaml --offline IN.lcmlog -o OUT.lcmlog --trajectory-out traj.tum [--map-out map.yaml]

#include "bus/runtime.h"
#include "mapper_node.h"

int main(int argc, char** argv) {
  cairn::mapper::Outputs outputs;
  return cairn::bus::runProcess(
      argc, argv, "mapper",
      [&](cairn::bus::Runtime& rt) {
        cairn::mapper::attachMapper(rt, rt.loadOptions<cairn::mapper::MapperProcessOptions>(), outputs);
      },
      [&](CLI::App& app) {
        app.add_option("--trajectory-out", outputs.trajectory_tum, "at the end, the optimised pose at every scan stamp (TUM)");
        app.add_option("--map-out", outputs.map_yaml, "at the end, the map as map_server PGM+YAML (MAP.yaml, MAP.pgm)");
      });
}
