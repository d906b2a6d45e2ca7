#pragma once

// One way to choose a SLAM algorithm: `algorithm` in the mapper config, and makeMapper().

#include <memory>
#include <string>

#include "core/options.h"
#include "mapping/graph_slam.h"
#include "mapping/mapper_interface.h"
#include "particle_slam/rbpf_mapper.h"

namespace cairn::slam {

// `algorithm: graph_slam` (configs/mapper.yaml) takes graph SLAM's keys at the top level
// (local_slam, pose_graph); `algorithm: rbpf` (configs/mapper/rbpf.yaml) the particle
// filter's under `rbpf`. Only the chosen algorithm's keys are read (and allowed).
struct MapperOptions {
  std::string algorithm = "graph_slam";
  mapping::GraphSlamOptions graph_slam;
  particle_slam::RbpfOptions rbpf;
  template <class V> void visit(V& v) {
    v("algorithm", algorithm, options::OneOf{"graph_slam", "rbpf"});
    if (algorithm == "rbpf") {
      v("rbpf", rbpf);
    } else {
      graph_slam.visit(v);
    }
  }
};

// The mapper `options.algorithm` names, starting an empty map.
std::unique_ptr<mapping::Mapper> makeMapper(const MapperOptions& options);

// Mapping continued from a saved state (mapping/map_state.h) with options.graph_slam
// (normally the state's own). Throws options::Error for an algorithm that keeps no state.
std::unique_ptr<mapping::Mapper> makeMapper(const MapperOptions& options, const mapping::MapState& state);

}  // namespace cairn::slam
