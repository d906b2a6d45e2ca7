#include "io/line_reader.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include <zlib.h>

namespace cairn::io {

LineReader::LineReader(const std::string& path) : path_(path) {
  file_ = gzopen(path.c_str(), "rb");
  if (!file_) throw std::runtime_error(path + ": cannot open: " + std::strerror(errno));
  std::error_code ec;
  file_size_ = static_cast<int64_t>(std::filesystem::file_size(path, ec));
  if (ec) file_size_ = 0;
  gzbuffer(static_cast<gzFile>(file_), 1 << 16);
}

LineReader::~LineReader() { gzclose(static_cast<gzFile>(file_)); }

bool LineReader::next(std::string* line) {
  auto* gz = static_cast<gzFile>(file_);
  line->clear();
  char buffer[8192];
  bool got_any = false;
  while (gzgets(gz, buffer, sizeof buffer)) {
    got_any = true;
    line->append(buffer);
    if (!line->empty() && line->back() == '\n') break;
  }
  int status = Z_OK;
  const char* message = gzerror(gz, &status);
  if (status != Z_OK && status != Z_STREAM_END) {
    error_ = path_ + ": line " + std::to_string(line_number_ + 1) + ": damaged gzip stream (" + message + ")";
    return false;
  }
  if (!got_any) return false;
  while (!line->empty() && (line->back() == '\n' || line->back() == '\r')) line->pop_back();
  ++line_number_;
  return true;
}

int64_t LineReader::bytesRead() const { return gzoffset(static_cast<gzFile>(file_)); }

}  // namespace cairn::io
