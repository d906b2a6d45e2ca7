#include "calib/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cairn::calib {
namespace {

constexpr double kPanelW = 300, kPanelH = 220, kMargin = 40, kTop = 40;

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3g", v);
  return text;
}

std::pair<double, double> range(const std::vector<double>& a, const std::vector<double>& b = {}) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto* v : {&a, &b}) {
    for (double x : *v) {
      if (!std::isfinite(x)) continue;
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  }
  if (!std::isfinite(lo)) return {0.0, 1.0};
  if (hi - lo < 1e-12) return {lo - 0.5, hi + 0.5};
  const double pad = 0.05 * (hi - lo);
  return {lo - pad, hi + pad};
}

void panel(std::string* svg, const ScatterPanel& p, double ox, double oy) {
  const auto [x0, x1] = range(p.x);
  const auto [y0, y1] = range(p.y_before, p.y_after);
  const double w = kPanelW - kMargin - 10, h = kPanelH - kMargin - 20;
  auto px = [&](double x) { return ox + kMargin + (x - x0) / (x1 - x0) * w; };
  auto py = [&](double y) { return oy + 20 + (1.0 - (y - y0) / (y1 - y0)) * h; };
  char line[512];
  std::snprintf(line, sizeof(line),
                "<rect x='%.1f' y='%.1f' width='%.1f' height='%.1f' fill='none' stroke='#888'/>\n"
                "<text x='%.1f' y='%.1f' font-size='12'>%s vs %s</text>\n",
                ox + kMargin, oy + 20, w, h, ox + kMargin, oy + 14, p.y_label.c_str(), p.title.c_str());
  *svg += line;
  if (y0 < 0 && y1 > 0) {
    std::snprintf(line, sizeof(line), "<line x1='%.1f' y1='%.1f' x2='%.1f' y2='%.1f' stroke='#ccc'/>\n", px(x0), py(0),
                  px(x1), py(0));
    *svg += line;
  }
  std::snprintf(line, sizeof(line),
                "<text x='%.1f' y='%.1f' font-size='10'>%s</text><text x='%.1f' y='%.1f' font-size='10' "
                "text-anchor='end'>%s</text>\n<text x='%.1f' y='%.1f' font-size='10' text-anchor='end'>%s</text>"
                "<text x='%.1f' y='%.1f' font-size='10' text-anchor='end'>%s</text>\n",
                ox + kMargin, oy + 20 + h + 12, number(x0).c_str(), ox + kMargin + w, oy + 20 + h + 12,
                number(x1).c_str(), ox + kMargin - 2, oy + 28, number(y1).c_str(), ox + kMargin - 2, oy + 20 + h,
                number(y0).c_str());
  *svg += line;
  const std::pair<const std::vector<double>*, const char*> series[] = {{&p.y_before, "#d62728"},
                                                                       {&p.y_after, "#1f77b4"}};
  for (const auto& [ys, colour] : series) {
    for (size_t i = 0; i < std::min(p.x.size(), ys->size()); ++i) {
      if (!std::isfinite((*ys)[i]) || !std::isfinite(p.x[i])) continue;
      std::snprintf(line, sizeof(line), "<circle cx='%.1f' cy='%.1f' r='2' fill='%s' fill-opacity='0.6'/>\n",
                    px(p.x[i]), py((*ys)[i]), colour);
      *svg += line;
    }
  }
}

}  // namespace

std::string renderScatterSvg(const std::string& title, const std::vector<ScatterPanel>& panels, int columns) {
  const int rows = static_cast<int>((panels.size() + static_cast<size_t>(columns) - 1) / static_cast<size_t>(columns));
  const double width = columns * kPanelW, height = kTop + rows * kPanelH;
  std::string svg;
  char line[512];
  std::snprintf(line, sizeof(line),
                "<svg xmlns='http://www.w3.org/2000/svg' width='%.0f' height='%.0f' font-family='sans-serif'>\n"
                "<rect width='100%%' height='100%%' fill='white'/>\n<text x='10' y='20' font-size='14'>%s</text>\n"
                "<text x='%.0f' y='20' font-size='12' fill='#d62728'>before</text>"
                "<text x='%.0f' y='20' font-size='12' fill='#1f77b4'>after</text>\n",
                width, height, title.c_str(), width - 110, width - 55);
  svg += line;
  for (size_t i = 0; i < panels.size(); ++i) {
    const double ox = static_cast<double>(i % static_cast<size_t>(columns)) * kPanelW;
    const double oy = kTop + static_cast<double>(i / static_cast<size_t>(columns)) * kPanelH;
    panel(&svg, panels[i], ox, oy);
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace cairn::calib
