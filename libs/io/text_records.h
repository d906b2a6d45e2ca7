#pragma once

// The loop shared by the one-record-per-line formats (relations, TUM, pose graphs).

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "io/skips.h"

namespace cairn::io {

using RecordLineFn = std::function<void(const std::vector<std::string_view>& tokens, const std::string& where)>;

// Calls fn with the tokens and "FILE: line N" of every line that is neither blank nor a
// '#' comment; a damaged gzip stream ends the loop and is added to `skips`. Throws
// std::runtime_error naming the file when it cannot be opened.
void forEachRecordLine(const std::string& path, Skips* skips, const RecordLineFn& fn);

}  // namespace cairn::io
