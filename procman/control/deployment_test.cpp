#include "control/deployment.h"

#include <cstdlib>

#include "testing/catch.h"

namespace cairn::procman {
namespace {

std::string command(const std::string& name, const std::string& host, const std::string& deps = "[]") {
  return "  - {name: " + name + ", host: " + host + ", group: g, exec: 'sleep 1', env: [], working_directory: '', " +
         "auto_start: true, restart: never, depends_on: " + deps + ", stop_timeout_s: 1.0}\n";
}

std::string errorOf(const std::string& text) {
  try {
    options::loadString<Deployment>(text, "deploy.yaml");
  } catch (const options::Error& e) {
    return e.what();
  }
  return "";
}

const std::string kHead = "name: test\nhosts: [robot, laptop]\ncommands:\n";

}  // namespace

TEST_CASE("a deployment loads and selects commands by name, group and all") {
  const auto d = options::loadString<Deployment>(kHead + command("a", "robot") + command("b", "laptop", "[a]"));
  CHECK(d.select("b") == std::vector<std::string>{"b"});
  CHECK(d.select("g").size() == 2);
  CHECK(d.select("all").size() == 2);
  CHECK(d.select("nothing").empty());
  const CommandOrder o = toOrder(*d.find("a"), true, 4);
  CHECK(o.spec.argv == std::vector<std::string>{"sleep", "1"});
  CHECK(o.restart_generation == 4);
}

TEST_CASE("bad deployments are refused with the reason") {
  CHECK(errorOf(kHead + command("a", "robot") + command("a", "laptop")).find("duplicate command name 'a'") != std::string::npos);
  CHECK(errorOf(kHead + command("a", "mars")).find("unknown host 'mars'") != std::string::npos);
  CHECK(errorOf(kHead + command("a", "robot", "[zz]")).find("unknown command 'zz'") != std::string::npos);
  CHECK(errorOf(kHead + command("a", "robot", "[c]") + command("b", "robot", "[a]") + command("c", "robot", "[b]"))
            .find("dependency cycle: a -> c -> b -> a") != std::string::npos);
  std::string unknown = kHead + command("a", "robot");
  unknown.insert(unknown.find("stop_timeout_s"), "colour: red, ");
  CHECK(errorOf(unknown).find("colour: unknown key") != std::string::npos);
}

}  // namespace cairn::procman

#include <filesystem>
#include <unistd.h>

namespace cairn::procman {

TEST_CASE("every bundled deployment loads and names programs that exist") {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator("configs/procman")) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    INFO(entry.path().string());
    const Deployment d = loadDeployment(entry.path().string());
    CHECK_FALSE(d.commands.empty());
    for (const auto& c : d.commands) {
      const CommandOrder order = toOrder(c, true, 0);
      const std::string& program = order.spec.argv.front();
      INFO(c.name << ": " << program);
      if (program.find('/') != std::string::npos) {
        CHECK(::access(program.c_str(), X_OK) == 0);  // built by now: tests run after the build
      } else {
        CHECK(std::system(("command -v " + program + " >/dev/null").c_str()) == 0);
      }
    }
  }
  CHECK(files >= 4);
}

}  // namespace cairn::procman
