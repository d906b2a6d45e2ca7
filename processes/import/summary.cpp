#include "summary.h"

#include <cstdio>

namespace cairn::import {
namespace {

template <class... Args> std::string format(const char* fmt, Args... args) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, fmt, args...);
  return buffer;
}

}  // namespace

std::string summary(const std::string& input, const ImportSink& sink, double input_mb, double seconds) {
  std::string out = "imported " + input + "\n";
  out += format("  %-18s %10s %20s %20s\n", "channel", "messages", "first (s)", "last (s)");
  for (const auto& [channel, stats] : sink.channels()) {
    out += format("  %-18s %10lld %20.6f %20.6f\n", channel.c_str(), static_cast<long long>(stats.messages),
                  utimeToSeconds(stats.first), utimeToSeconds(stats.last));
    if (stats.reordered > 0) {
      out += format("  %-18s %10lld stamps out of order (up to %.3f s off their neighbours, within the %.3f s "
                    "window): reordered\n",
                    "", static_cast<long long>(stats.reordered), utimeToSeconds(stats.max_reorder_us),
                    utimeToSeconds(sink.reorderWindow()));
    }
  }
  out += format("  time span %.6f .. %.6f (%.1f s)\n", utimeToSeconds(sink.firstUtime()),
                utimeToSeconds(sink.lastUtime()), utimeToSeconds(sink.lastUtime() - sink.firstUtime()));
  if (const auto& m = sink.mount()) {
    out += format("  mount T_%s_%s = (%.4f m, %.4f m, %.4f rad) on %s\n", m->frame_id.c_str(),
                  m->child_frame_id.c_str(), m->x_m, m->y_m, m->yaw_rad + 0.0, kMountChannel);
  } else {
    out += "  mount: none in the recording and no --config\n";
  }
  for (const auto& [what, n] : sink.notImported().byReason()) {
    out += format("  not imported: %lld %s\n", static_cast<long long>(n), what.c_str());
  }
  out += format("  skipped %lld records (%lld with implausible values)\n", static_cast<long long>(sink.skips().total()),
                static_cast<long long>(sink.implausibleCount()));
  for (const auto& [reason, n] : sink.skips().byReason()) {
    out += format("    %8lld  %s\n", static_cast<long long>(n), reason.c_str());
  }
  if (!sink.skips().examples().empty()) out += "  first skipped:\n";
  for (const auto& example : sink.skips().examples()) out += "    " + example + "\n";
  out += format("  %.2f MB in %.3f s: %.1f MB/s\n", input_mb, seconds, seconds > 0 ? input_mb / seconds : 0.0);
  return out;
}

}  // namespace cairn::import
