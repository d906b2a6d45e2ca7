#include "control/output_buffer.h"

namespace cairn::procman {

OutputBuffer::~OutputBuffer() {
  if (file_) std::fclose(file_);
}

bool OutputBuffer::openFile(const std::string& path) {
  if (file_) std::fclose(file_);
  file_ = std::fopen(path.c_str(), "a");
  return file_ != nullptr;
}

void OutputBuffer::append(const char* data, size_t size) {
  if (file_) {
    std::fwrite(data, 1, size, file_);
    std::fflush(file_);
  }
  for (size_t i = 0; i < size; ++i) {
    if (data[i] == '\n') {
      addLine(std::move(partial_));
      partial_.clear();
    } else if (partial_.size() < 4096) {
      partial_ += data[i];
    }
  }
}

void OutputBuffer::flushPartialLine() {
  if (!partial_.empty()) addLine(std::move(partial_));
  partial_.clear();
}

void OutputBuffer::addLine(std::string line) {
  if (new_lines_.size() < max_lines_) new_lines_.push_back(line);
  lines_.push_back(std::move(line));
  while (lines_.size() > max_lines_) lines_.pop_front();
}

std::vector<std::string> OutputBuffer::takeNewLines() {
  std::vector<std::string> lines;
  lines.swap(new_lines_);
  return lines;
}

}  // namespace cairn::procman
