#pragma once

#include <string>

#include "core/options.h"
#include "mapper_options.h"
#include "particle_slam/rbpf_mapper.h"

namespace cairn::bench {

// A mapper config for the particle filter (configs/mapper/rbpf*.yaml): `algorithm: rbpf`,
// the filter's keys under `rbpf`, and the same `process` keys as graph SLAM's configs.
struct RbpfMapperConfig {
  std::string algorithm = "rbpf";
  particle_slam::RbpfOptions rbpf;
  mapper::ProcessOptions process;
  template <class V> void visit(V& v) {
    v("algorithm", algorithm, options::OneOf{"rbpf"});
    v("rbpf", rbpf);
    v("process", process);
  }
};

}  // namespace cairn::bench
