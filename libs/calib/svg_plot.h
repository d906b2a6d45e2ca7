#pragma once

// Small scatter plots as SVG: panels in a grid, each with two point series (before and
// after), axes with their ranges, and titles. No plotting dependency.

#include <string>
#include <vector>

namespace cairn::calib {

struct ScatterPanel {
  std::string title;    // the cause on x
  std::string y_label;  // the residual on y
  std::vector<double> x, y_before, y_after;
};

// Renders the panels in `columns` columns.
std::string renderScatterSvg(const std::string& title, const std::vector<ScatterPanel>& panels, int columns = 3);

}  // namespace cairn::calib
