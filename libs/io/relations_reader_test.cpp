#include "io/relations_reader.h"

#include "io/test_support.h"
#include "testing/catch.h"

using namespace cairn::io;
using namespace cairn::io::testing;

TEST_CASE("relations lines give microsecond stamps and the relative pose") {
  const auto path = writeTempFile("r.relations", std::string("976052905.167303 976052911.885496 -0.056990 -0.128430 0 0 0 -1.682210\n"
                                                              "1215.571 1216.2 1 2 0 0 0 nan\n"
                                                              "1 2 3\n"
                                                              "1215.571 1216.2 1 2 0 0 0 0.5\n"));
  const auto result = readRelations(path);
  REQUIRE(result.relations.size() == 2);
  CHECK(result.relations[0].utime1 == 976052905167303LL);
  CHECK(result.relations[0].utime2 == 976052911885496LL);
  CHECK(result.relations[0].T_1_2.yaw() == Approx(-1.682210));
  CHECK(result.relations[1].utime1 == 1215571000LL);
  CHECK(result.skips.count("bad relation line") == 2);
  CHECK_THAT(result.skips.examples().at(0), Catch::Contains("r.relations: line 2"));
}

TEST_CASE("relations with absurd values are bad, with their line") {
  const auto path = writeTempFile("absurd.relations", std::string("1 2 1e308 0 0 0 0 0\n1e308 2 1 0 0 0 0 0\n"
                                                                   "1 2 1 0 0 0 0 1e300\n1 2 1 0 0 0 0 0.5\n"));
  const auto result = readRelations(path);
  CHECK(result.relations.size() == 1);
  CHECK(result.skips.count("bad relation values") == 3);
  CHECK_THAT(result.skips.examples().at(0), Catch::Contains("absurd.relations: line 1"));
}
