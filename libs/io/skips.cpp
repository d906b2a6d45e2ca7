#include "io/skips.h"

namespace cairn::io {

void Skips::add(const std::string& reason, const std::string& where, const std::string& detail) {
  ++total_;
  if (++by_reason_[reason] == 1 && examples_.size() < kMaxExamples) {
    examples_.push_back(where + ": " + reason + (detail.empty() ? "" : " (" + detail + ")"));
    example_reasons_.push_back(reason);
  }
}

void Skips::merge(const Skips& other) {
  total_ += other.total_;
  for (size_t i = 0; i < other.examples_.size(); ++i) {
    if (by_reason_.count(other.example_reasons_[i]) || examples_.size() >= kMaxExamples) continue;
    examples_.push_back(other.examples_[i]);
    example_reasons_.push_back(other.example_reasons_[i]);
  }
  for (const auto& [reason, n] : other.by_reason_) by_reason_[reason] += n;
}

int64_t Skips::count(const std::string& reason) const {
  const auto it = by_reason_.find(reason);
  return it == by_reason_.end() ? 0 : it->second;
}

int64_t Skips::countStartingWith(const std::string& prefix) const {
  int64_t n = 0;
  for (const auto& [reason, count] : by_reason_) {
    if (reason.rfind(prefix, 0) == 0) n += count;
  }
  return n;
}

std::string atLine(const std::string& file, int64_t line) { return file + ": line " + std::to_string(line); }
std::string atByte(const std::string& file, int64_t offset) { return file + ": byte " + std::to_string(offset); }

}  // namespace cairn::io
