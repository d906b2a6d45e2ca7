#pragma once

#include <string>

#include "import_sink.h"

namespace cairn::import {

// Messages per channel, time span, mount, skipped records by reason with the first few
// places, and the import speed.
std::string summary(const std::string& input, const ImportSink& sink, double input_mb, double seconds);

}  // namespace cairn::import
