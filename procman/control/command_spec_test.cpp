#include "control/command_spec.h"

#include "testing/catch.h"

namespace cairn::procman {

TEST_CASE("command lines split on spaces and keep quoted words") {
  std::vector<std::string> argv;
  REQUIRE(splitCommandLine("build/bin/cairn-sim --config 'my file.yaml'  -v", &argv));
  CHECK(argv == std::vector<std::string>{"build/bin/cairn-sim", "--config", "my file.yaml", "-v"});
  REQUIRE(splitCommandLine("sh -c \"echo hi; exit 3\"", &argv));
  CHECK(argv.back() == "echo hi; exit 3");
  CHECK_FALSE(splitCommandLine("sh -c 'unterminated", &argv));
  CHECK_FALSE(splitCommandLine("   ", &argv));
}

TEST_CASE("restart policies parse from their names") {
  RestartPolicy policy;
  REQUIRE(parseRestartPolicy("on_failure", &policy));
  CHECK(policy == RestartPolicy::kOnFailure);
  CHECK(toString(RestartPolicy::kAlways) == "always");
  CHECK_FALSE(parseRestartPolicy("sometimes", &policy));
}

}  // namespace cairn::procman
