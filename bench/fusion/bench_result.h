#pragma once

// What each part of the fusion bench hands back: markdown for the terminal and JSON.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace cairn::bench {

struct BenchPart {
  std::string markdown;
  nlohmann::json json;
};

// The three filters the bench compares, with their configs (relative to the repo).
struct FilterRun {
  const char* name;
  const char* config;
};

}  // namespace cairn::bench
