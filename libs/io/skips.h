#pragma once

// What a reader could not read: a count per reason and the first few places, each
// "FILE: line N: what" or "FILE: byte N: what". Readers add to it and keep going.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace cairn::io {

class Skips {
 public:
  static constexpr size_t kMaxExamples = 20;

  // `reason` is the short key counted in summaries; `where` names file and position;
  // `detail` says what exactly was wrong there.
  void add(const std::string& reason, const std::string& where, const std::string& detail = "");
  void merge(const Skips& other);

  int64_t total() const { return total_; }
  int64_t count(const std::string& reason) const;
  // Added up over the reasons that start with `prefix` (readers name damaged lines "bad ...").
  int64_t countStartingWith(const std::string& prefix) const;
  const std::map<std::string, int64_t>& byReason() const { return by_reason_; }
  // "where: reason (detail)" for the first place of each reason, for up to kMaxExamples reasons.
  const std::vector<std::string>& examples() const { return examples_; }

 private:
  int64_t total_ = 0;
  std::map<std::string, int64_t> by_reason_;
  std::vector<std::string> examples_;
  std::vector<std::string> example_reasons_;  // parallel to examples_
};

// "FILE: line N" and "FILE: byte N", the two ways readers name a place.
std::string atLine(const std::string& file, int64_t line);
std::string atByte(const std::string& file, int64_t offset);

}  // namespace cairn::io
