#include "session_frames.h"

#include <sys/stat.h>

#include <algorithm>
#include <filesystem>

#include "frame_writer.h"

namespace cairn::dashboard {

std::string helloFrame(uint64_t session, bool authorized, const DashboardOptions& o) {
  FrameWriter frame("hello", 6);
  frame.field("session", session).field("authorized", authorized).field("logger_command", o.logger_command);
  frame.field("teleop_max_speed_mps", o.teleop.max_speed_mps).field("teleop_max_yaw_rate_radps", o.teleop.max_yaw_rate_radps);
  frame.field("logs_dir", o.playback.logs_dir);
  return frame.str();
}

std::string noticeFrame(const std::string& level, const std::string& text) {
  return FrameWriter("notice", 2).field("level", level).field("text", text).str();
}

std::string fieldsFrame(const std::string& channel, const std::string& type, const FieldList& fields) {
  return FrameWriter("fields", 4)
      .field("channel", channel)
      .field("type", type)
      .field("paths", fields.paths)
      .field("arrays", fields.arrays)
      .str();
}

std::string resetFrame(const std::string& mode) { return FrameWriter("reset", 1).field("mode", mode).str(); }

std::vector<LogFile> listLogs(const std::string& dir, size_t max_files) {
  namespace fs = std::filesystem;
  std::vector<LogFile> logs;
  std::error_code ec;
  fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec);
  for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (it.depth() > 3) it.disable_recursion_pending();
    if (!it->is_regular_file(ec)) continue;
    const std::string name = it->path().filename().string();
    const bool log = (name.find(".lcmlog") != std::string::npos || name.rfind("lcmlog-", 0) == 0) &&
                     name.find(".tmp") == std::string::npos;
    if (!log) continue;
    LogFile file;
    file.path = it->path().string();
    file.bytes = static_cast<int64_t>(it->file_size(ec));
    struct stat st {};
    if (::stat(file.path.c_str(), &st) == 0) file.mtime_s = static_cast<int64_t>(st.st_mtime);
    logs.push_back(file);
    if (logs.size() >= 10 * max_files) break;  // a huge folder: enough to pick from
  }
  std::sort(logs.begin(), logs.end(), [](const LogFile& a, const LogFile& b) { return a.mtime_s > b.mtime_s; });
  if (logs.size() > max_files) logs.resize(max_files);
  return logs;
}

std::string logsFrame(const std::string& dir, const std::vector<LogFile>& logs) {
  FrameWriter frame("logs", 2);
  frame.field("dir", dir);
  auto& packer = frame.key("files");
  packer.pack_array(static_cast<uint32_t>(logs.size()));
  for (const auto& log : logs) {
    packer.pack_map(3);
    put(packer, "path", log.path);
    put(packer, "bytes", log.bytes);
    put(packer, "mtime_s", log.mtime_s);
  }
  return frame.str();
}

}  // namespace cairn::dashboard
