#pragma once

// The time line of a recording: the longest run of its stamps, in file order, that never
// goes back. Readers judge the other stamps against it, so that one corrupt stamp (far in
// the future or the past) loses only its own record, never every record after it.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace cairn::io {

// Indices into `stamps` of a longest non-decreasing subsequence, in order. O(n log n).
std::vector<size_t> longestNonDecreasing(const std::vector<int64_t>& stamps);

}  // namespace cairn::io
