// cairn-mapper: graph SLAM over the bus, live or over a log:
//   cairn-mapper --config configs/mapper/intel.yaml --offline IN.lcmlog -o OUT.lcmlog --trajectory-out traj.tum

#include "bus/runtime.h"
#include "mapper_node.h"

int main(int argc, char** argv) {
  std::string trajectory_out;
  return cairn::bus::runProcess(
      argc, argv, "mapper",
      [&](cairn::bus::Runtime& rt) {
        cairn::mapper::attachMapper(rt, rt.loadOptions<cairn::mapper::MapperProcessOptions>(), trajectory_out);
      },
      [&](CLI::App& app) {
        app.add_option("--trajectory-out", trajectory_out, "at the end, the optimised pose at every scan stamp (TUM)");
      });
}
