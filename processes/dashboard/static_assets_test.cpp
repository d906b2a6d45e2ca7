#include "static_assets.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/options.h"
#include "testing/catch.h"

namespace cairn::dashboard {

TEST_CASE("every file the page references, and every module they import, must exist") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("cairn_assets_test_" + std::to_string(getpid()));
  fs::create_directories(dir / "js");
  std::ofstream(dir / "index.html") << R"(<link rel="stylesheet" href="style.css"><script src="vendor/lib.js"></script>
<script type="module" src="js/main.js"></script><a href="https://example.com/x.js">x</a>)";
  std::ofstream(dir / "style.css") << "";
  std::ofstream(dir / "js/main.js") << "import { a } from \"./a.js\";\nimport * as b from './b.js';\n";
  std::ofstream(dir / "js/a.js") << "export const a = 1; import \"../c.js\";";
  CHECK(missingAssets(dir.string()) == std::vector<std::string>{"c.js", "js/b.js", "vendor/lib.js"});
  CHECK_THROWS_AS(requireAssets(dir.string()), options::Error);
  for (const char* f : {"c.js", "js/b.js"}) std::ofstream(dir / f) << "";
  fs::create_directories(dir / "vendor");
  std::ofstream(dir / "vendor/lib.js") << "";
  CHECK(missingAssets(dir.string()).empty());
  CHECK(missingAssets((dir / "nowhere").string()) == std::vector<std::string>{"index.html"});
  fs::remove_all(dir);
}

TEST_CASE("the dashboard's own page is complete") {
  CHECK(missingAssets("processes/dashboard/web").empty());
}

}  // namespace cairn::dashboard
