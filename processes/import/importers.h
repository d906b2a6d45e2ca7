#pragma once

// One function per input format; each reads the file into the sink, adds the reader's
// skips to the sink's, and sets the lidar mount. Throws std::runtime_error when the file
// cannot be opened at all.

#include <string>

#include "import_config.h"
#include "import_sink.h"
#include "progress.h"

namespace cairn::import {

void importBag(const std::string& path, const ImportSettings& settings, ImportSink& sink, Progress& progress);
void importCarmen(const std::string& path, const ImportSettings& settings, ImportSink& sink, Progress& progress);
void importMines(const std::string& path, const ImportSettings& settings, ImportSink& sink, Progress& progress);

}  // namespace cairn::import
