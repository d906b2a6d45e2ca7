#include <cstdlib>
#include <string>

#include "core/options.h"
#include "mapping/graph_slam.h"
#include "testing/catch.h"

namespace cairn::mapping {

TEST_CASE("configs/mapper.yaml sets every graph SLAM option to its default") {
  const char* source_dir = std::getenv("CAIRN_SOURCE_DIR");
  const std::string path = std::string(source_dir ? source_dir : ".") + "/configs/mapper.yaml";
  const auto loaded = options::loadFile<GraphSlamOptions>(path);
  CHECK(options::toYaml(loaded) == options::toYaml(GraphSlamOptions{}));
}

TEST_CASE("graph SLAM options reject inconsistent ranges") {
  auto yaml = YAML::Load(options::toYaml(GraphSlamOptions{}));
  yaml["local_slam"]["min_range_m"] = 40.0;
  YAML::Emitter out;
  out << yaml;
  CHECK_THROWS_WITH(options::loadString<GraphSlamOptions>(out.c_str(), "mapper.yaml"),
                    Catch::Contains("min_range_m must be below max_range_m"));
}


}  // namespace cairn::mapping
