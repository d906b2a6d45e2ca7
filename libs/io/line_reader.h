#pragma once

// Reads a text file line by line, gzip-compressed or plain (zlib tells them apart),
// counting lines from 1 for error messages.

#include <cstdint>
#include <string>

namespace cairn::io {

class LineReader {
 public:
  // Throws std::runtime_error naming the file when it cannot be opened.
  explicit LineReader(const std::string& path);
  ~LineReader();
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  // The next line without its end-of-line characters; false at the end of the file or
  // at a damaged gzip stream (see error()).
  bool next(std::string* line);

  int64_t lineNumber() const { return line_number_; }
  // Compressed bytes consumed so far, for progress reports.
  int64_t bytesRead() const;
  int64_t fileSize() const { return file_size_; }
  const std::string& path() const { return path_; }
  // Non-empty when reading stopped at damage rather than at the end of the file.
  const std::string& error() const { return error_; }

 private:
  std::string path_;
  void* file_ = nullptr;  // gzFile, kept opaque so that users need not include zlib
  int64_t line_number_ = 0;
  int64_t file_size_ = 0;
  std::string error_;
};

}  // namespace cairn::io
