#pragma once

// Where the wheels slip: a box of the map proposed from the residuals of a model. Inside a
// slip region SLAM sees (1 - s) of the predicted motion, turns included; the slip is fitted
// per grid cell, a seed cell at min_z standard errors from none is grown by neighbours at
// least half as far on the same side, and each edge of the cells' box then moves to where
// the fitted slip explains the windows best.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "calib/model.h"
#include "calib/windows.h"

namespace cairn::calib {

// The box (x_min, y_min, x_max, y_max) where the wheels slip, if the residuals of `model`
// point to one.
std::optional<Eigen::Vector4d> proposeSlipRegion(const ModelState& model, const Predictor& predictor,
                                                 const std::vector<Window>& windows, double cell_m, double min_z);

}  // namespace cairn::calib
