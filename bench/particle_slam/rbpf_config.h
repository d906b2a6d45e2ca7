#pragma once

#include "mapper_options.h"

namespace cairn::bench {

// The particle-filter config cairn-mapper reads (configs/mapper/rbpf*.yaml).
using RbpfMapperConfig = mapper::RbpfMapperProcessOptions;

}  // namespace cairn::bench
