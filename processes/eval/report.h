#pragma once

// Text and JSON reports of the metrics, for people and for scripts.

#include <string>

#include <nlohmann/json.hpp>

#include "eval/ate.h"
#include "eval/relations_metric.h"

namespace cairn::evaltool {

nlohmann::json toJson(const eval::ErrorStats& stats);
nlohmann::json toJson(const eval::RelationsResult& result);
nlohmann::json toJson(const eval::AteResult& result);
nlohmann::json toJson(const eval::LookupOptions& lookup);

std::string toText(const eval::RelationsResult& result);
std::string toText(const eval::AteResult& result);

// The last line of defence: throws when a number in the report is not finite (such a metric
// is an error, never a result).
void checkFinite(const nlohmann::json& json);

}  // namespace cairn::evaltool
