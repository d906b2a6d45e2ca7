#pragma once

#include <string>
#include <vector>

namespace cairn::procman {

enum class RestartPolicy { kNever, kOnFailure, kAlways };

bool parseRestartPolicy(const std::string& text, RestartPolicy* policy);
std::string toString(RestartPolicy policy);

// How to run one command.
struct CommandSpec {
  std::string name;
  std::vector<std::string> argv;
  std::vector<std::string> env;  // "NAME=value", added to the deputy's environment
  std::string working_directory;
  RestartPolicy restart = RestartPolicy::kNever;
  double stop_timeout_s = 3.0;
};

// Splits a command line on spaces; single or double quotes keep spaces, no other
// shell syntax. Returns false for an unterminated quote or an empty line.
bool splitCommandLine(const std::string& line, std::vector<std::string>* argv);

}  // namespace cairn::procman
