#include "slam/mapper_factory.h"

#include "core/options_check.h"
#include "mapping/map_state.h"

namespace cairn::slam {

std::unique_ptr<mapping::Mapper> makeMapper(const MapperOptions& options) {
  options::check(options, "mapper options");  // options built in code are checked as a config is
  if (options.algorithm == "rbpf") return std::make_unique<particle_slam::RbpfMapper>(options.rbpf);
  return std::make_unique<mapping::GraphSlam>(options.graph_slam);
}

std::unique_ptr<mapping::Mapper> makeMapper(const MapperOptions& options, const mapping::MapState& state) {
  if (options.algorithm != "graph_slam") {
    throw options::Error("algorithm " + options.algorithm + " keeps no state to continue from (graph_slam does)");
  }
  return std::make_unique<mapping::GraphSlam>(state, options.graph_slam);
}

}  // namespace cairn::slam
