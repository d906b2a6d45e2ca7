#include "io/time_line.h"

#include "testing/catch.h"

using cairn::io::longestNonDecreasing;

TEST_CASE("the time line skips a stamp far ahead or far back and keeps equal stamps") {
  CHECK(longestNonDecreasing({}).empty());
  CHECK(longestNonDecreasing({1, 2, 900, 3, 4}) == std::vector<size_t>{0, 1, 3, 4});
  CHECK(longestNonDecreasing({900, 1, 2, 3}) == std::vector<size_t>{1, 2, 3});
  CHECK(longestNonDecreasing({5, 6, -100, 7, 7, 8}) == std::vector<size_t>{0, 1, 3, 4, 5});
}
