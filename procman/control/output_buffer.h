#pragma once

#include <cstdio>
#include <deque>
#include <string>
#include <vector>

namespace cairn::procman {

// The output of a command: the last lines in memory, every byte in a file (if given).
class OutputBuffer {
 public:
  explicit OutputBuffer(size_t max_lines = 200) : max_lines_(max_lines) {}
  ~OutputBuffer();
  OutputBuffer(const OutputBuffer&) = delete;
  OutputBuffer& operator=(const OutputBuffer&) = delete;

  // Appends to `path` from now on; returns false if it cannot be opened.
  bool openFile(const std::string& path);
  void append(const char* data, size_t size);
  void flushPartialLine();

  const std::deque<std::string>& lines() const { return lines_; }
  // Lines completed since the last call, for publishing.
  std::vector<std::string> takeNewLines();

 private:
  void addLine(std::string line);

  size_t max_lines_;
  std::deque<std::string> lines_;
  std::vector<std::string> new_lines_;
  std::string partial_;
  std::FILE* file_ = nullptr;
};

}  // namespace cairn::procman
