// YAML options (libs/core/options): a config before the input's first NUL byte and, after
// it, the base.yaml that its `extends:` may name; parsed with the extends machinery and
// read strictly into graph SLAM's options (the largest options tree; a mapper config's
// `process` block belongs to the process and is removed first).

#include "core/options.h"
#include "fuzz_files.h"
#include "mapping/graph_slam.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto [config, base] = cairn::fuzz::splitAtNul(data, size);
  cairn::fuzz::writeFile("base.yaml", base);
  const std::string path = cairn::fuzz::writeFile("config.yaml", config);
  try {
    YAML::Node node = cairn::options::parseYamlFile(path);
    if (node.IsMap()) node.remove("process");
    (void)cairn::options::loadNode<cairn::mapping::GraphSlamOptions>(node, path);
  } catch (const std::runtime_error&) {
    // options::Error (file:line:col, key, reason) and yaml-cpp's own errors.
  }
  return 0;
}
