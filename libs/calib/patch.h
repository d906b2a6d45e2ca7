#pragma once

// A config patch (cairn-calibrate's config_patch.yaml) read back into effects of the
// model, the inverse of Effect::patch(): how a patch found on one log is scored on another
// log of the same robot (cairn-calibrate --apply).

#include <map>
#include <string>
#include <vector>

#include "calib/model.h"

namespace cairn::calib {

// file -> dotted key -> value(s), as Effect::patch() writes them (nested maps below a file
// are joined with '.').
using PatchMap = std::map<std::string, std::map<std::string, std::vector<double>>>;

// Throws std::runtime_error naming the file and the reason.
PatchMap readPatch(const std::string& path);

struct PatchModel {
  ModelState model;                  // the patch's effects, parameters relative to the declared model
  std::vector<std::string> ignored;  // "file: key" entries no effect reads
};
// Throws std::runtime_error for a value of the wrong size.
PatchModel modelFromPatch(const PatchMap& patch, const DeclaredModel& declared);

}  // namespace cairn::calib
