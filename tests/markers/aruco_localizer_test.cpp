// cairn-localizer's ArUco mode with odometry, as processes: cairn-camera-sim drives the
// field with wheel odometry and a camera that goes blind for 2 s of every 5,
// cairn-marker-detector finds the markers, cairn-localizer (configs/localizer/aruco.yaml)
// publishes POSE_LOCALIZED at every odometry message. The pose stays continuous and near
// the truth while no marker is in view and snaps back when they are; bad detections
// (a wrong id, unknown ids, grazing views, empty frames) give a status and no jump.

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <functional>
#include <fstream>
#include <map>

#include "bus/lcm_bus.h"
#include "bus/log_file.h"
#include "cairn/camera_markers_t.hpp"
#include "cairn/localization_status_t.hpp"
#include "cairn/marker_localizer_status_t.hpp"
#include "cairn/pose2_stamped_t.hpp"
#include "cairn/wheel_odometry_t.hpp"
#include "markers/learned_model.h"
#include "markers/setup.h"
#include "support/log_messages.h"
#include "support/process.h"
#include "testing/catch.h"
#include "testing/read_file.h"

namespace cairn {
namespace {

using namespace std::chrono_literals;

std::string tempPath(const std::string& name) { return testing::tempPath("aruco_test", name); }
std::string bin(const std::string& name) { return testing::binDir() + "/" + name; }
int runChild(const std::vector<std::string>& argv) { return testing::runToEnd(argv, tempPath("children.txt"), 60s); }

// configs/markers/camera_sim_blind.yaml: blind from 3 to 5 s of every 5 s.
bool blind(double t_s) { return std::fmod(t_s, 5.0) >= 3.0; }

struct PoseError {
  double t_s;           // since the first truth
  double position_m;
  double yaw_rad;
  double step_excess_m;  // how much further the pose moved since the previous one than the truth did
};

std::vector<PoseError> poseErrors(const std::map<int64_t, cairn::pose2_stamped_t>& truth,
                                  const std::vector<cairn::pose2_stamped_t>& poses) {
  std::vector<PoseError> out;
  const cairn::pose2_stamped_t* previous = nullptr;
  const cairn::pose2_stamped_t* previous_truth = nullptr;
  for (const auto& p : poses) {
    const auto it = truth.find(p.utime);
    if (it == truth.end() || truth.empty()) continue;
    const auto& t = it->second;
    PoseError e;
    e.t_s = static_cast<double>(p.utime - truth.begin()->first) * 1e-6;
    e.position_m = std::hypot(p.x_m - t.x_m, p.y_m - t.y_m);
    e.yaw_rad = std::abs(std::remainder(p.yaw_rad - t.yaw_rad, 2.0 * M_PI));
    e.step_excess_m = previous ? std::hypot(p.x_m - previous->x_m, p.y_m - previous->y_m) -
                                     std::hypot(t.x_m - previous_truth->x_m, t.y_m - previous_truth->y_m)
                               : 0.0;
    previous = &p;
    previous_truth = &t;
    out.push_back(e);
  }
  return out;
}

std::map<int64_t, cairn::pose2_stamped_t> truthIn(const std::string& log) {
  std::map<int64_t, cairn::pose2_stamped_t> truth;
  for (const auto& t : testing::logMessages<cairn::pose2_stamped_t>(log, "GROUND_TRUTH")) truth[t.utime] = t;
  return truth;
}

// Copies a log, passing every CAMERA_MARKERS message (and its index) through `edit`.
void rewriteMarkers(const std::string& in, const std::string& out,
                    const std::function<void(int, cairn::camera_markers_t*)>& edit) {
  bus::LogReader reader(in);
  bus::LogWriter writer(out);
  int n = 0;
  while (auto event = reader.next()) {
    cairn::camera_markers_t msg;
    if (event->channel == "CAMERA_MARKERS" && msg.decode(event->data.data(), 0, static_cast<int>(event->data.size())) > 0) {
      edit(n++, &msg);
      msg.num_markers = static_cast<int32_t>(msg.markers.size());
      std::vector<uint8_t> bytes(static_cast<size_t>(msg.getEncodedSize()));
      msg.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
      writer.write(event->utime, event->channel, bytes.data(), bytes.size());
    } else {
      writer.write(event->utime, event->channel, event->data.data(), event->data.size());
    }
  }
}

}  // namespace

TEST_CASE("aruco: with odometry the pose is continuous while the camera is blind and corrects after, deterministically") {
  const std::string sim = tempPath("sim.lcmlog"), det = tempPath("det.lcmlog"), a = tempPath("a.lcmlog"),
                    b = tempPath("b.lcmlog");
  REQUIRE(runChild({bin("cairn-camera-sim"), "--config", "configs/markers/camera_sim_blind.yaml", "--duration", "11", "-o", sim}) == 0);
  REQUIRE(runChild({bin("cairn-marker-detector"), "--config", "configs/markers/detector.yaml", "--offline", sim,
                    "--copy-input", "-o", det}) == 0);
  for (const auto& out : {a, b}) {
    REQUIRE(runChild({bin("cairn-localizer"), "--config", "configs/localizer/aruco.yaml", "--offline", det, "-o", out}) == 0);
  }
  CHECK(testing::readFileBytes(a) == testing::readFileBytes(b));

  const auto odometry = testing::logMessages<cairn::wheel_odometry_t>(sim, "ODOM_WHEEL");
  const auto poses = testing::logMessages<cairn::pose2_stamped_t>(a, "POSE_LOCALIZED");
  const auto corrections = testing::logMessages<cairn::pose2_stamped_t>(a, "TF_MAP_ODOM");
  CHECK(odometry.size() == 550);
  // A pose at every odometry message once three marker poses agreed (frames 0-2, odometry 10 on).
  CHECK(poses.size() >= 535);
  REQUIRE(corrections.size() == poses.size());
  const auto errors = poseErrors(truthIn(sim), poses);
  REQUIRE(errors.size() == poses.size());
  double in_view_sum = 0.0, max_blind = 0.0, max_blind_yaw = 0.0, max_excess = 0.0, max_after = 0.0, max_after_yaw = 0.0;
  int in_view = 0, blind_n = 0;
  for (const auto& e : errors) {
    max_excess = std::max(max_excess, e.step_excess_m);
    if (blind(e.t_s)) {
      ++blind_n;
      max_blind = std::max(max_blind, e.position_m);
      max_blind_yaw = std::max(max_blind_yaw, e.yaw_rad);
    } else if (std::fmod(e.t_s, 5.0) >= 0.5 && e.t_s > 1.0) {  // half a second after the markers came back
      ++in_view;
      in_view_sum += e.position_m;
      max_after = std::max(max_after, e.position_m);
      max_after_yaw = std::max(max_after_yaw, e.yaw_rad);
    }
  }
  CHECK(blind_n >= 190);            // 2 x 2 s at 50 Hz
  CHECK(max_blind < 0.015);         // odometry alone: 2 % scale and 0.05 rad/m drift over 2 s
  CHECK(max_blind_yaw < 0.05);
  CHECK(in_view_sum / in_view < 0.002);
  CHECK(max_after < 0.005);         // corrected after the blind stretch
  CHECK(max_after_yaw < 0.01);
  // No jump: the largest step beyond the truth's is the correction of the drift, never more.
  CHECK(max_excess < 0.006);
  CHECK(max_excess < max_blind);
  // T_map_base = T_map_odom * T_odom_base at every stamp.
  const auto& c = corrections[300];
  const auto& p = poses[300];
  const auto odom = std::find_if(odometry.begin(), odometry.end(), [&](const auto& o) { return o.utime == p.utime; });
  REQUIRE(odom != odometry.end());
  const double cy = std::cos(c.yaw_rad), sy = std::sin(c.yaw_rad);
  CHECK(std::abs(c.x_m + cy * odom->x_m - sy * odom->y_m - p.x_m) < 1e-9);
  CHECK(std::abs(c.y_m + sy * odom->x_m + cy * odom->y_m - p.y_m) < 1e-9);

  const auto status = testing::logMessages<cairn::localization_status_t>(a, "LOCALIZATION_STATUS");
  REQUIRE(!status.empty());
  CHECK(status.back().algorithm == "aruco");
  CHECK(status.back().state == "tracking");
  CHECK(status.back().num_scans == 110);
  const auto markers = testing::logMessages<cairn::marker_localizer_status_t>(a, "MARKER_LOCALIZER_STATUS");
  REQUIRE(!markers.empty());
  CHECK(markers.back().method == "planar");
  CHECK(markers.back().frames_without_pose >= 40);  // the blind frames, and the two before the start
  CHECK(markers.back().jumps_rejected == 0);
  for (const std::string& path : {sim, det, a, b, tempPath("children.txt")}) std::filesystem::remove(path);
}

TEST_CASE("aruco: a wrong id, unknown ids, grazing views and empty frames give a status and no pose jump") {
  const std::string sim = tempPath("sim2.lcmlog"), det = tempPath("det2.lcmlog"), bad = tempPath("bad2.lcmlog"),
                    fused = tempPath("fused2.lcmlog"), only = tempPath("only2.lcmlog");
  REQUIRE(runChild({bin("cairn-camera-sim"), "--config", "configs/markers/camera_sim.yaml", "--duration", "6", "-o", sim}) == 0);
  REQUIRE(runChild({bin("cairn-marker-detector"), "--config", "configs/markers/detector.yaml", "--offline", sim,
                    "--copy-input", "-o", det}) == 0);
  rewriteMarkers(det, bad, [](int n, cairn::camera_markers_t* msg) {
    if (n < 5) return;
    if (n % 10 == 3) {  // only the floor markers, each a row and a column off: a consistent wrong pose
      std::vector<cairn::camera_marker_t> floor;
      for (auto m : msg->markers) {
        if (m.id >= 36) continue;
        m.id = (m.id + 7) % 36;
        floor.push_back(m);
      }
      msg->markers = floor;
    }
    for (auto& m : msg->markers) {
      if (n % 10 == 5) {
        m.id = 99;  // not on the field
        m.known = false;
      }
      if (n % 10 == 7) m.viewing_angle_rad = 1.5;  // almost edge-on
    }
    if (n % 10 == 9) {
      msg->markers.clear();
      msg->status = "no_markers";
    }
  });
  REQUIRE(runChild({bin("cairn-localizer"), "--config", "configs/localizer/aruco.yaml", "--offline", bad, "-o", fused}) == 0);
  REQUIRE(runChild({bin("cairn-localizer"), "--config", "configs/localizer/aruco_markers_only.yaml", "--offline", bad, "-o", only}) == 0);
  const auto truth = truthIn(sim);
  const auto fused_errors = poseErrors(truth, testing::logMessages<cairn::pose2_stamped_t>(fused, "POSE_LOCALIZED"));
  CHECK(fused_errors.size() >= 280);
  for (const auto& e : fused_errors) {  // a wrong id's pose is 35 cm off
    CHECK(e.position_m < 0.01);
    CHECK(e.step_excess_m < 0.003);
  }
  for (const auto& e : poseErrors(truth, testing::logMessages<cairn::pose2_stamped_t>(only, "POSE_LOCALIZED"))) {
    CHECK(e.position_m < 0.02);
  }
  for (const auto& log : {fused, only}) {
    const auto status = testing::logMessages<cairn::marker_localizer_status_t>(log, "MARKER_LOCALIZER_STATUS");
    REQUIRE(!status.empty());
    CHECK(status.back().frames == 60);
    CHECK(status.back().markers_unknown_id > 0);
    CHECK(status.back().markers_grazing > 0);
    CHECK(status.back().jumps_rejected >= 3);  // of the wrong-id frames 13, 23, 33, 43, 53
    CHECK(status.back().frames_without_pose >= 20);
  }
  for (const std::string& path : {sim, det, bad, fused, only, tempPath("children.txt")}) std::filesystem::remove(path);
}

TEST_CASE("aruco: the localizer loads a learned model by config (a per-marker k-NN from the markers, and a CNN from the images)") {
  const std::string sim = tempPath("sim3.lcmlog"), det = tempPath("det3.lcmlog");
  REQUIRE(runChild({bin("cairn-camera-sim"), "--config", "configs/markers/camera_sim.yaml", "--duration", "3", "-o", sim}) == 0);
  REQUIRE(runChild({bin("cairn-marker-detector"), "--config", "configs/markers/detector.yaml", "--offline", sim,
                    "--copy-input", "-o", det}) == 0);
  // Training frames at the poses the log drives through (every fifth truth), rendered afresh.
  const markers::Setup setup = markers::loadSetupFile("configs/markers/setup.yaml");
  const markers::MarkerRenderer renderer(*setup.layout, *setup.camera, setup.render);
  const markers::MarkerDetector detector(*setup.layout, *setup.camera);
  std::vector<Pose2> poses;
  int n = 0;
  for (const auto& [utime, t] : truthIn(sim)) {
    if (n++ % 5 == 0) poses.emplace_back(t.x_m, t.y_m, t.yaw_rad);
  }
  markers::CnnOptions cnn;
  cnn.input_width = 40, cnn.input_height = 30, cnn.channels = {4, 8}, cnn.hidden = 16, cnn.epochs = 3;
  const auto frames = markers::renderFrames(poses, renderer, detector, markers::ImageEffects{}, 5, &cnn);
  for (const std::string concept : {"per_marker", "image"}) {
    INFO(concept);
    markers::LearnedModelOptions options;
    options.concept = concept;
    options.regressor.kind = "knn";
    options.per_marker = {"kind", true, "marker"};
    options.cnn = cnn;
    markers::LearnedModel model(*setup.layout, options);
    model.train(frames);
    const std::string model_path = tempPath(concept + ".yml.gz"), config = tempPath(concept + ".yaml"),
                      out = tempPath(concept + ".lcmlog");
    model.save(model_path);
    std::ofstream(config) << "extends: " << std::filesystem::absolute("configs/localizer/aruco_markers_only.yaml").string()
                          << "\nlearned_model: " << model_path << "\n";
    REQUIRE(runChild({bin("cairn-localizer"), "--config", config, "--offline", det, "-o", out}) == 0);
    const auto status = testing::logMessages<cairn::marker_localizer_status_t>(out, "MARKER_LOCALIZER_STATUS");
    REQUIRE(!status.empty());
    CHECK(status.back().method == (concept == "image" ? "cnn image" : "knn per-marker"));
    CHECK(status.back().frames == 30);
    const auto errors = poseErrors(truthIn(sim), testing::logMessages<cairn::pose2_stamped_t>(out, "POSE_LOCALIZED"));
    if (concept == "per_marker") {  // the k-NN saw these very poses
      CHECK(errors.size() >= 20);
      for (const auto& e : errors) CHECK(e.position_m < 0.02);
    } else {  // the CNN, three epochs in, only has to give a pose for every image (the gate may hold some back)
      CHECK(status.back().poses_published >= 1);
      CHECK(status.back().poses_published + status.back().jumps_rejected == 30);
    }
    // Another field's model, or a key the localizer does not know, stops it at start with the reason.
    std::ofstream(config, std::ios::app) << "mlp_model: old\n";
    CHECK(runChild({bin("cairn-localizer"), "--config", config, "--offline", det, "-o", out}) != 0);
    for (const std::string& path : {model_path, config, out}) std::filesystem::remove(path);
  }
  const std::string config = tempPath("missing.yaml");
  std::ofstream(config) << "extends: " << std::filesystem::absolute("configs/localizer/aruco.yaml").string()
                        << "\nlearned_model: " << tempPath("no_such_model.yml") << "\n";
  CHECK(runChild({bin("cairn-localizer"), "--config", config, "--offline", det, "-o", tempPath("x.lcmlog")}) != 0);
  const auto log = testing::readFileBytes(tempPath("children.txt"));
  CHECK(std::string(log.begin(), log.end()).find("learned_model") != std::string::npos);
  for (const std::string& path : {sim, det, config, tempPath("x.lcmlog"), tempPath("children.txt")}) std::filesystem::remove(path);
}

TEST_CASE("aruco: camera simulator, detector and localizer live over LCM stay near the truth through a blind stretch") {
  const std::string url = "udpm://239.255.76.67:" + std::to_string(20000 + (getpid() + 47) % 20000) + "?ttl=0";
  bus::LcmBus bus(url);
  std::map<int64_t, cairn::pose2_stamped_t> truth;
  std::vector<cairn::pose2_stamped_t> poses;
  std::vector<cairn::localization_status_t> status;
  int corrections = 0;
  bus.subscribe<cairn::pose2_stamped_t>("GROUND_TRUTH", [&](const auto& msg) { truth[msg.utime] = msg; });
  bus.subscribe<cairn::pose2_stamped_t>("POSE_LOCALIZED", [&](const auto& msg) { poses.push_back(msg); });
  bus.subscribe<cairn::pose2_stamped_t>("TF_MAP_ODOM", [&](const auto&) { ++corrections; });
  bus.subscribe<cairn::localization_status_t>("LOCALIZATION_STATUS", [&](const auto& msg) { status.push_back(msg); });
  const std::string log = tempPath("live.txt");
  testing::ChildProcess localizer({bin("cairn-localizer"), "--config", "configs/localizer/aruco.yaml", "--lcm-url", url}, log);
  testing::ChildProcess detector({bin("cairn-marker-detector"), "--config", "configs/markers/detector.yaml", "--lcm-url", url}, log);
  testing::ChildProcess camera({bin("cairn-camera-sim"), "--config", "configs/markers/camera_sim_blind.yaml", "--lcm-url", url}, log);
  // Through the first blind stretch (3-5 s) and a second of markers after it.
  REQUIRE(testing::waitUntil([&] { return !truth.empty() && truth.rbegin()->first - truth.begin()->first > 6'200'000; },
                             [&] { bus.handle(20); }, 20s));
  for (auto* child : {&camera, &detector, &localizer}) {
    child->signal(SIGINT);
    CHECK(child->waitFor(5s).value_or(-1) == 0);
  }
  const auto errors = poseErrors(truth, poses);
  CHECK(errors.size() >= 150);
  CHECK(corrections >= static_cast<int>(poses.size()) - 5);
  int blind_n = 0;
  for (const auto& e : errors) {
    blind_n += blind(e.t_s);
    CHECK(e.position_m < 0.015);
    CHECK(e.step_excess_m < 0.005);
    if (e.t_s > 5.5) CHECK(e.position_m < 0.005);
  }
  CHECK(blind_n >= 50);
  REQUIRE(!status.empty());
  CHECK(status.back().algorithm == "aruco");
  std::filesystem::remove(log);
}

}  // namespace cairn
