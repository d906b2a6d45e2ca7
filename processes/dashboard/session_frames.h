#pragma once

// Frames for one page rather than for a view: what it may do, notices about its
// requests, the fields of a channel, the logs it may open, and the reset that starts a
// view over (a seek, or a switch between live and playback).

#include <cstdint>
#include <string>
#include <vector>

#include "dashboard_options.h"
#include "message_paths.h"

namespace cairn::dashboard {

std::string helloFrame(uint64_t session, bool authorized, const DashboardOptions& options);
std::string noticeFrame(const std::string& level, const std::string& text);
std::string fieldsFrame(const std::string& channel, const std::string& type, const FieldList& fields);
// mode: "live" or "playback".
std::string resetFrame(const std::string& mode);

struct LogFile {
  std::string path;
  int64_t bytes = 0;
  int64_t mtime_s = 0;
};
// LCM logs under dir (lcm-logger's names: *.lcmlog*, lcmlog-*), newest first, at most max_files.
std::vector<LogFile> listLogs(const std::string& dir, size_t max_files = 500);
std::string logsFrame(const std::string& dir, const std::vector<LogFile>& logs);

}  // namespace cairn::dashboard
