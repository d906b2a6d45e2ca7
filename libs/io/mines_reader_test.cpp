#include "io/mines_reader.h"

#include "io/test_support.h"
#include "testing/catch.h"

using namespace cairn::io;
using namespace cairn::io::testing;

namespace {

std::string minesLine(long utime, long left, long right, const std::string& range = "1500") {
  std::string line = std::to_string(utime) + " 0 " + std::to_string(left) + " " + std::to_string(right);
  for (size_t i = 4; i < MinesReader::kFirstRangeField; ++i) line += " 0";
  for (size_t i = 0; i < MinesReader::kNumBeams; ++i) line += " " + (i == 0 ? range : std::to_string(i));
  return line + " 0\n";
}

}  // namespace

TEST_CASE("Mines reader reads stamp, ticks and 682 ranges in mm") {
  MinesReader reader(writeTempFile("ok.dat", minesLine(212387282, 29221, 25178) + "\n" + minesLine(212487282, 29300, 25200)));
  const auto first = reader.next();
  REQUIRE(first);
  CHECK(first->utime == 212387282);
  CHECK(first->left_ticks == 29221);
  CHECK(first->right_ticks == 25178);
  REQUIRE(first->ranges_mm.size() == 682);
  CHECK(first->ranges_mm[0] == 1500);
  CHECK(first->ranges_mm[681] == 681);
  CHECK(reader.next());
  CHECK_FALSE(reader.next());
}

TEST_CASE("Mines lines that are short or have NaN are skipped with their line number") {
  const std::string data = minesLine(1, 2, 3) + "1 0 2 3 4\n" + minesLine(2, 2, 3, "nan") + minesLine(3, 2, 3);
  MinesReader reader(writeTempFile("bad.dat", data));
  int n = 0;
  while (reader.next()) ++n;
  CHECK(n == 2);
  CHECK(reader.skips().count("bad scan line") == 2);
  CHECK_THAT(reader.skips().examples().at(0), Catch::Contains("bad.dat: line 2") && Catch::Contains("too few fields"));
}
