#include <string>

#include "core/options.h"
#include "mapping/graph_slam.h"
#include "testing/catch.h"

namespace cairn::mapping {

TEST_CASE("graph SLAM options reject inconsistent ranges") {
  auto yaml = YAML::Load(options::toYaml(GraphSlamOptions{}));
  yaml["local_slam"]["min_range_m"] = 40.0;
  YAML::Emitter out;
  out << yaml;
  CHECK_THROWS_WITH(options::loadString<GraphSlamOptions>(out.c_str(), "mapper.yaml"),
                    Catch::Contains("min_range_m must be below max_range_m"));
}

TEST_CASE("graph SLAM options built in code with an out-of-range value are refused where graph SLAM is built") {
  GraphSlamOptions options;
  options.local_slam.max_range_m = -1.0;
  CHECK_THROWS_MATCHES(GraphSlam(options), options::Error,
                       Catch::Matchers::Message("graph SLAM options: local_slam.max_range_m: value -1 must be at least 0.01"));
  options = GraphSlamOptions{};
  options.local_slam.min_range_m = 40.0;  // the cross-field check (isValid) runs too
  CHECK_THROWS_AS(GraphSlam(options), options::Error);
  CHECK_NOTHROW(GraphSlam(GraphSlamOptions{}));
}

}  // namespace cairn::mapping
