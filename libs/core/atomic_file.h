#pragma once

// Writing a file so that a crash at any moment leaves either the old file or the new one,
// whole: the bytes go to PATH.tmp in the same folder, are fsync'ed, renamed over PATH, and
// the folder is fsync'ed so that the rename itself survives a power cut. A reader that
// opened the old file keeps reading the old bytes.

#include <string>
#include <string_view>

namespace cairn {

// Throws std::runtime_error naming `path` and the system's reason; on failure PATH is
// untouched and PATH.tmp removed.
void writeFileAtomically(const std::string& path, std::string_view bytes);

}  // namespace cairn
