#pragma once

#include "mapper_options.h"

namespace cairn::bench {

// The particle-filter config cairn-mapper reads (configs/mapper/rbpf*.yaml, algorithm: rbpf).
using RbpfMapperConfig = mapper::MapperProcessOptions;

}  // namespace cairn::bench
