// cairn-mapper: graph SLAM or (`algorithm: rbpf`) the particle filter over the bus, live or over a log:
//   cairn-mapper --config configs/mapper/intel.yaml --offline IN.lcmlog -o OUT.lcmlog --trajectory-out traj.tum [--map-out map.yaml]

#include "bus/runtime.h"
#include "mapper_node.h"

int main(int argc, char** argv) {
  cairn::mapper::Outputs outputs;
  return cairn::bus::runProcess(
      argc, argv, "mapper",
      [&](cairn::bus::Runtime& rt) {
        // `algorithm: rbpf` selects the particle filter (configs/mapper/rbpf*.yaml); configs
        // without the key are graph SLAM's.
        const std::string& path = rt.flags().config_path;
        const YAML::Node config = path.empty() ? YAML::Node() : cairn::options::parseYamlFile(path);
        if (config["algorithm"] && config["algorithm"].IsScalar() && config["algorithm"].Scalar() == "rbpf") {
          cairn::mapper::attachRbpfMapper(rt, cairn::options::loadNode<cairn::mapper::RbpfMapperProcessOptions>(config, path),
                                          outputs);
        } else {
          cairn::mapper::attachMapper(rt, rt.loadOptions<cairn::mapper::MapperProcessOptions>(), outputs);
        }
      },
      [&](CLI::App& app) {
        app.add_option("--trajectory-out", outputs.trajectory_tum, "at the end, the optimised pose at every scan stamp (TUM)");
        app.add_option("--map-out", outputs.map_yaml, "at the end, the map as map_server PGM+YAML (MAP.yaml, MAP.pgm)");
      });
}
