#pragma once

// The files the page needs: index.html, every local file it references (src=, href=)
// and every module those scripts import, transitively. The server refuses to start
// when one is missing, rather than serve a page that says "connected" and shows nothing.

#include <string>
#include <vector>

namespace cairn::dashboard {

// The referenced files under static_dir that do not exist (relative paths), in the
// order they were found; index.html itself when it is missing.
std::vector<std::string> missingAssets(const std::string& static_dir);

// Throws options::Error naming static_dir and every missing file.
void requireAssets(const std::string& static_dir);

}  // namespace cairn::dashboard
