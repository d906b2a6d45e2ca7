#include "slam/mapper_factory.h"

#include <stdexcept>
#include <string>

#include "mapping/map_state.h"
#include "mapping/testing_world.h"
#include "testing/catch.h"

namespace cairn::slam {
namespace {

namespace mt = mapping::testing;

// Tests run from the repository root.
std::string configPath(const std::string& name) { return "configs/" + name; }

// A mapper config without the process keys (cairn-mapper's own), as makeMapper takes it.
MapperOptions loadWithoutProcess(const std::string& name) {
  YAML::Node node = options::parseYamlFile(configPath(name));
  node.remove("process");
  return options::loadNode<MapperOptions>(node, name);
}

// A few scans of the loop world, each with its odometry.
void drive(mapping::Mapper& mapper, int scans) {
  const mt::World world = mt::makeLoopWorld();
  const std::vector<Pose2> truth = mt::loopTrajectory(0.2, 2.0);
  for (int i = 0; i < scans; ++i) {
    const Utime utime = 1'000'000 + static_cast<Utime>(i) * 200'000;
    mapper.addOdometry(utime, truth[static_cast<size_t>(i)]);
    mapper.addScan(utime, mt::simulateScan(world, truth[static_cast<size_t>(i)], mt::LidarModel{180, 20.0}));
  }
}

}  // namespace

TEST_CASE("configs/mapper.yaml is graph SLAM with every option at its default") {
  const auto loaded = options::loadFile<MapperOptions>(configPath("mapper.yaml"));
  CHECK(loaded.algorithm == "graph_slam");
  CHECK(options::toYaml(loaded.graph_slam) == options::toYaml(mapping::GraphSlamOptions{}));
}

TEST_CASE("the algorithm key picks the mapper, and only its keys are allowed") {
  const MapperOptions rbpf = loadWithoutProcess("mapper/rbpf.yaml");
  CHECK(rbpf.algorithm == "rbpf");
  CHECK(rbpf.rbpf.filter.num_particles == 30);
  auto mapper = makeMapper(rbpf);
  CHECK_FALSE(mapper->savesState());
  CHECK_THROWS_AS(mapper->captureState(), std::logic_error);
  drive(*mapper, 5);
  const mapping::MapperStatus status = mapper->status();
  REQUIRE(status.particle_filter);
  CHECK(status.particle_filter->num_particles == 30);

  auto graph = makeMapper(MapperOptions{});
  CHECK(graph->savesState());
  CHECK_FALSE(graph->status().particle_filter);

  CHECK_THROWS_WITH(options::loadString<MapperOptions>("algorithm: gmapping\n", "m.yaml"),
                    Catch::Contains("m.yaml:1:12: algorithm: 'gmapping' is not one of: graph_slam, rbpf"));
  // Graph SLAM's keys in a particle-filter config are a mistake, not ignored.
  YAML::Node node = YAML::Load(options::toYaml(rbpf));
  node["local_slam"] = YAML::Load(options::toYaml(mapping::LocalSlamOptions{}));
  CHECK_THROWS_WITH(options::loadNode<MapperOptions>(node, "m.yaml"), Catch::Contains("local_slam: unknown key"));
}

TEST_CASE("graph SLAM continues from its captured state, and the particle filter has none to continue from") {
  MapperOptions graph_options;
  graph_options.graph_slam.pose_graph.run_in_background = false;
  auto graph = makeMapper(graph_options);
  drive(*graph, 10);
  graph->finish();
  const mapping::MapState state = graph->captureState();
  auto continued = makeMapper(graph_options, state);
  CHECK(continued->status().num_nodes == graph->status().num_nodes);
  CHECK(continued->trajectory().size() == graph->trajectory().size());

  MapperOptions rbpf;
  rbpf.algorithm = "rbpf";
  CHECK_THROWS_AS(makeMapper(rbpf, state), options::Error);
}

TEST_CASE("mapper options built in code with an out-of-range value get options::Error from makeMapper") {
  MapperOptions rbpf;
  rbpf.algorithm = "rbpf";
  rbpf.rbpf.filter.num_particles = 0;
  CHECK_THROWS_MATCHES(makeMapper(rbpf), options::Error,
                       Catch::Matchers::Message("mapper options: rbpf.filter.num_particles: value 0 is out of range [1, 100000]"));
  MapperOptions unknown;
  unknown.algorithm = "gmapping";
  CHECK_THROWS_WITH(makeMapper(unknown), Catch::Contains("algorithm"));
}

}  // namespace cairn::slam
