#include "core/options.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/options_check.h"
#include "testing/catch.h"

namespace cairn {
namespace {

struct LidarOptions {
  double range_max_m = 12.0;
  int num_beams = 360;
  std::string model = "rplidar_a2";
  template <class V> void visit(V& v) {
    v("range_max_m", range_max_m, options::Range(0.1, 100.0));
    v("num_beams", num_beams, options::AtLeast(1));
    v("model", model, options::OneOf{"rplidar_a2", "sick_lms", "hokuyo_urg"});
  }
};

struct RobotOptions {
  std::string name;
  bool simulate = false;
  std::vector<double> mount_xyyaw;
  LidarOptions lidar;
  std::vector<LidarOptions> extra_lidars;
  double min_speed_mps = 0.0;
  double max_speed_mps = 1.0;
  template <class V> void visit(V& v) {
    v("name", name);
    v("simulate", simulate);
    v("mount_xyyaw", mount_xyyaw, options::Size(3));
    v("lidar", lidar);
    v("extra_lidars", extra_lidars);
    v("min_speed_mps", min_speed_mps);
    v("max_speed_mps", max_speed_mps);
  }
  bool isValid(std::string* error) const {
    if (min_speed_mps <= max_speed_mps) return true;
    *error = "min_speed_mps must not exceed max_speed_mps";
    return false;
  }
};

const char* kGood = R"(
name: r1
simulate: true
mount_xyyaw: [0.1, 0.0, 0.0]
lidar: {range_max_m: 8.0, num_beams: 400, model: sick_lms}
extra_lidars:
  - {range_max_m: 4.0, num_beams: 682, model: hokuyo_urg}
min_speed_mps: 0.0
max_speed_mps: 1.5
)";

std::string errorOf(const std::string& text) {
  try {
    options::loadString<RobotOptions>(text, "robot.yaml");
  } catch (const options::Error& e) {
    return e.what();
  }
  return "";
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("options load every key of a nested struct") {
  const auto robot = options::loadString<RobotOptions>(kGood);
  CHECK(robot.name == "r1");
  CHECK(robot.simulate);
  CHECK(robot.mount_xyyaw == std::vector<double>{0.1, 0.0, 0.0});
  CHECK(robot.lidar.range_max_m == 8.0);
  CHECK(robot.lidar.model == "sick_lms");
  REQUIRE(robot.extra_lidars.size() == 1);
  CHECK(robot.extra_lidars[0].num_beams == 682);
}

TEST_CASE("options round-trip through YAML") {
  const auto robot = options::loadString<RobotOptions>(kGood);
  const auto again = options::loadString<RobotOptions>(options::toYaml(robot));
  CHECK(again.lidar.num_beams == robot.lidar.num_beams);
  CHECK(again.extra_lidars[0].model == "hokuyo_urg");
  CHECK(again.max_speed_mps == robot.max_speed_mps);
}

TEST_CASE("an unknown key stops loading with file, line and key, and the known key closest to it") {
  const auto error = errorOf(replace(kGood, "num_beams: 400", "num_beams: 400, num_beam: 3"));
  CHECK(error == "robot.yaml:5:43: lidar.num_beam: unknown key; did you mean `num_beams`?");
}

TEST_CASE("a misspelt key is named where it is written, with the key it was meant to be") {
  // The misspelling is also a missing key: the unknown one is what the user has to fix.
  CHECK(errorOf(replace(kGood, "num_beams: 400", "num_beam: 400")) ==
        "robot.yaml:5:27: lidar.num_beam: unknown key; did you mean `num_beams`?");
  CHECK(errorOf(replace(kGood, "max_speed_mps: 1.5", "max_sped_mps: 1.5")) ==
        "robot.yaml:9:1: max_sped_mps: unknown key; did you mean `max_speed_mps`?");
  // Two letters swapped count as one edit.
  CHECK(errorOf(replace(kGood, "range_max_m: 8.0", "rnage_max_m: 8.0")).find("did you mean `range_max_m`?") !=
        std::string::npos);
}

TEST_CASE("an unknown key far from every known key gets no suggestion") {
  CHECK(errorOf(std::string(kGood) + "wheel_base_m: 0.3\n") == "robot.yaml:10:1: wheel_base_m: unknown key");
  // A missing key with an unrelated unknown key beside it: the missing one is reported.
  CHECK(errorOf(replace(kGood, "simulate: true", "colour: red")).find(": simulate: missing key") != std::string::npos);
}

TEST_CASE("the closest word is offered only when it is close") {
  const std::vector<std::string> known{"range_max_m", "num_beams", "model", "x_m", "y_m"};
  CHECK(options::detail::closestWord("num_beam", known) == "num_beams");
  CHECK(options::detail::closestWord("rnage_max_m", known) == "range_max_m");
  CHECK(options::detail::closestWord("modle", known) == "model");
  CHECK(options::detail::closestWord("z_m", known).has_value());
  CHECK_FALSE(options::detail::closestWord("beams", known).has_value());
  CHECK_FALSE(options::detail::closestWord("a", {"b"}).has_value());
  CHECK_FALSE(options::detail::closestWord("anything", {}).has_value());
}

TEST_CASE("a missing key stops loading") {
  const auto error = errorOf(replace(kGood, "simulate: true\n", ""));
  CHECK(error.find("robot.yaml:") == 0);
  CHECK(error.find("simulate: missing key") != std::string::npos);
}

TEST_CASE("a wrong type stops loading") {
  CHECK(errorOf(replace(kGood, "num_beams: 400", "num_beams: many")).find("lidar.num_beams: expected an integer, got 'many'") != std::string::npos);
  CHECK(errorOf(replace(kGood, "num_beams: 400", "num_beams: 4.5")).find("expected an integer") != std::string::npos);
  CHECK(errorOf(replace(kGood, "simulate: true", "simulate: 3")).find("simulate: expected a boolean") != std::string::npos);
  CHECK(errorOf(replace(kGood, "lidar: {", "lidar: 3\nx: {")).find("lidar: expected a map") != std::string::npos);
}

TEST_CASE("out-of-range and invalid values stop loading") {
  CHECK(errorOf(replace(kGood, "range_max_m: 8.0", "range_max_m: 800")).find("lidar.range_max_m: value 800 is out of range [0.1, 100]") != std::string::npos);
  CHECK(errorOf(replace(kGood, "model: sick_lms", "model: velodyne")).find("'velodyne' is not one of") != std::string::npos);
  CHECK(errorOf(replace(kGood, "[0.1, 0.0, 0.0]", "[0.1]")).find("mount_xyyaw: expected 3 elements") != std::string::npos);
  CHECK(errorOf(replace(kGood, "max_speed_mps: 1.5", "max_speed_mps: -1")).find("min_speed_mps must not exceed") != std::string::npos);
}

TEST_CASE("numbers that are not finite stop loading, inside lists too") {
  CHECK(errorOf(replace(kGood, "[0.1, 0.0, 0.0]", "[0.1, .nan, 0.0]")) ==
        "robot.yaml:4:20: mount_xyyaw[1]: expected a finite number, got '.nan'");
  CHECK(errorOf(replace(kGood, "[0.1, 0.0, 0.0]", "[-.inf, 0.0, 0.0]")).find("mount_xyyaw[0]: expected a finite number") !=
        std::string::npos);
  CHECK(errorOf(replace(kGood, "max_speed_mps: 1.5", "max_speed_mps: .NaN")).find("max_speed_mps: expected a finite number") !=
        std::string::npos);
}

TEST_CASE("a key given twice stops loading, naming both lines") {
  CHECK(errorOf(std::string(kGood) + "max_speed_mps: 2.0\n") == "robot.yaml:10:1: max_speed_mps: duplicate key (first at line 9)");
  CHECK(errorOf(replace(kGood, "num_beams: 400", "num_beams: 400, num_beams: 3")).find("num_beams: duplicate key") !=
        std::string::npos);
}

TEST_CASE("malformed YAML names the position") {
  const auto error = errorOf("name: [unclosed\nsimulate: true\n");
  CHECK(error.find("robot.yaml:") == 0);
  CHECK(error.find("YAML syntax error") != std::string::npos);
}

TEST_CASE("a preset extends a base file and overrides single keys") {
  const std::string dir = "/tmp/cairn_options_test_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/base.yaml") << kGood;
  std::ofstream(dir + "/preset.yaml") << "extends: base.yaml\nlidar: {num_beams: 720}\n";
  const auto robot = options::loadFile<RobotOptions>(dir + "/preset.yaml");
  CHECK(robot.lidar.num_beams == 720);
  CHECK(robot.lidar.model == "sick_lms");
  CHECK(robot.max_speed_mps == 1.5);
  std::ofstream(dir + "/typo.yaml") << "extends: base.yaml\nlidar: {num_beams: 720, rnage_max_m: 3}\n";
  CHECK_THROWS_WITH(options::loadFile<RobotOptions>(dir + "/typo.yaml"), Catch::Contains("lidar.rnage_max_m: unknown key"));
  std::ofstream(dir + "/loop.yaml") << "extends: loop.yaml\n";
  CHECK_THROWS_WITH(options::loadFile<RobotOptions>(dir + "/loop.yaml"), Catch::Contains("nested too deeply"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("an error inside an extends: base names the base file, its line and column") {
  const std::string dir = "/tmp/cairn_options_test_base_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/base.yaml") << replace(kGood, "num_beams: 400", "num_beam: 400");
  std::ofstream(dir + "/preset.yaml") << "extends: base.yaml\nmax_speed_mps: 2.0\n";
  CHECK_THROWS_WITH(options::loadFile<RobotOptions>(dir + "/preset.yaml"),
                    dir + "/base.yaml:5:27: lidar.num_beam: unknown key; did you mean `num_beams`?");
  // The base of a base, and a value error rather than a key error.
  std::ofstream(dir + "/root.yaml") << replace(kGood, "range_max_m: 8.0", "range_max_m: 800");
  std::ofstream(dir + "/middle.yaml") << "extends: root.yaml\nname: r2\n";
  std::ofstream(dir + "/top.yaml") << "extends: middle.yaml\nlidar: {num_beams: 720}\n";
  CHECK_THROWS_WITH(options::loadFile<RobotOptions>(dir + "/top.yaml"),
                    dir + "/root.yaml:5:22: lidar.range_max_m: value 800 is out of range [0.1, 100]");
  // A key of the preset itself, inside a map that merges with the base's, keeps its line.
  std::ofstream(dir + "/good.yaml") << kGood;
  std::ofstream(dir + "/typo.yaml") << "extends: good.yaml\nlidar: {num_beams: 720, rnage_max_m: 3}\n";
  CHECK_THROWS_WITH(options::loadFile<RobotOptions>(dir + "/typo.yaml"),
                    dir + "/typo.yaml:2:25: lidar.rnage_max_m: unknown key; did you mean `range_max_m`?");
  // A base that cannot be read is named where it is extended.
  std::ofstream(dir + "/orphan.yaml") << "name: r3\nextends: nowhere.yaml\n";
  CHECK_THROWS_WITH(options::loadFile<RobotOptions>(dir + "/orphan.yaml"),
                    dir + "/orphan.yaml:2:10: extends: " + dir + "/nowhere.yaml: cannot open file");
  std::filesystem::remove_all(dir);
}

TEST_CASE("a missing file is a clear error") {
  CHECK_THROWS_WITH(options::loadFile<RobotOptions>("/nonexistent/robot.yaml"), "/nonexistent/robot.yaml: cannot open file");
}

TEST_CASE("a device, a folder or an oversized file is refused, not read forever") {
  CHECK_THROWS_WITH(options::loadFile<RobotOptions>("/dev/zero"), "/dev/zero: not a regular file");
  CHECK_THROWS_WITH(options::loadFile<RobotOptions>("/tmp"), "/tmp: not a regular file");
  const std::string dir = "/tmp/cairn_options_test_dev_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/zero.yaml") << "extends: /dev/zero\n";
  CHECK_THROWS_WITH(options::loadFile<RobotOptions>(dir + "/zero.yaml"), Catch::EndsWith("/dev/zero: not a regular file"));
  std::ofstream(dir + "/big.yaml") << std::string(100, '#');
  CHECK_THROWS_WITH(options::readFile(dir + "/big.yaml", 64), Catch::Contains("big.yaml: larger than 64 bytes"));
  CHECK(options::readFile(dir + "/big.yaml", 100).size() == 100);
  std::filesystem::remove_all(dir);
}

namespace {
struct CheckedInner {
  std::vector<double> gains{1.0, 2.0};
  double lo = 0.0, hi = 1.0;
  template <class V> void visit(V& v) {
    v("gains", gains);
    v("lo", lo);
    v("hi", hi);
  }
  bool isValid(std::string* error) const {
    if (lo < hi) return true;
    *error = "lo must be below hi";
    return false;
  }
};
struct CheckedOuter {
  int iterations = 5;
  std::string mode = "fast";
  CheckedInner inner;
  template <class V> void visit(V& v) {
    v("iterations", iterations, options::AtLeast(1));
    v("mode", mode, options::OneOf{"fast", "exact"});
    v("inner", inner);
  }
};
}  // namespace

TEST_CASE("options built in code are checked as a config file is: ranges, words, finite numbers, isValid") {
  CHECK_NOTHROW(options::check(CheckedOuter{}, "outer"));
  CheckedOuter o;
  o.iterations = 0;
  CHECK_THROWS_MATCHES(options::check(o, "outer"), options::Error,
                       Catch::Matchers::Message("outer: iterations: value 0 must be at least 1"));
  o = CheckedOuter{};
  o.mode = "slow";
  CHECK_THROWS_AS(options::check(o, "outer"), options::Error);
  o = CheckedOuter{};
  o.inner.gains[1] = std::nan("");
  CHECK_THROWS_WITH(options::check(o, "outer"), "outer: inner.gains[1]: expected a finite number");
  o = CheckedOuter{};
  o.inner.lo = 2.0;
  CHECK_THROWS_WITH(options::check(o, "outer"), "outer: inner: lo must be below hi");
  CHECK(&options::checked(o.inner.gains, "gains") == &o.inner.gains);
}

}  // namespace cairn
