#include "control/command_spec.h"

namespace cairn::procman {

bool parseRestartPolicy(const std::string& text, RestartPolicy* policy) {
  if (text == "never") *policy = RestartPolicy::kNever;
  else if (text == "on_failure") *policy = RestartPolicy::kOnFailure;
  else if (text == "always") *policy = RestartPolicy::kAlways;
  else return false;
  return true;
}

std::string toString(RestartPolicy policy) {
  switch (policy) {
    case RestartPolicy::kNever: return "never";
    case RestartPolicy::kOnFailure: return "on_failure";
    case RestartPolicy::kAlways: return "always";
  }
  return "never";
}

bool splitCommandLine(const std::string& line, std::vector<std::string>* argv) {
  argv->clear();
  std::string current;
  bool in_word = false;
  char quote = 0;
  for (char c : line) {
    if (quote) {
      if (c == quote) quote = 0;
      else current += c;
    } else if (c == '\'' || c == '"') {
      quote = c;
      in_word = true;
    } else if (c == ' ' || c == '\t') {
      if (in_word) argv->push_back(current);
      current.clear();
      in_word = false;
    } else {
      current += c;
      in_word = true;
    }
  }
  if (quote) return false;
  if (in_word) argv->push_back(current);
  return !argv->empty();
}

}  // namespace cairn::procman
