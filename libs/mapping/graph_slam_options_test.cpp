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

}  // namespace cairn::mapping
