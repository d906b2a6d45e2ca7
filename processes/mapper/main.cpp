// cairn-mapper: graph SLAM or the particle filter (`algorithm: graph_slam | rbpf`) over the bus,
// live or over a log:
//   cairn-mapper --config configs/mapper/imported.yaml --offline IN.lcmlog -o OUT.lcmlog --trajectory-out traj.tum
//     [--trajectory-frame base|lidar] [--map-out map.yaml]
//     [--save-state map.state] [--load-state earlier.state] [--constraints-out constraints.txt]
//     [--checkpoint-every S]
// A mapper that resumes after a crash: --save-state X --load-state X --checkpoint-every 30.

#include <malloc.h>

#include "bus/runtime.h"
#include "mapper_node.h"

// What --help says.
const cairn::bus::ProcessInfo kInfo{
    "mapper", "graph SLAM or the particle filter: the map and the robot's pose in it",
    {"LIDAR_SCAN", "ODOM_WHEEL (or ODOM_ESTIMATE, POSE_ODOM)", "IMU (imu_yaw_prior)", "TF_STATIC"},
    {"MAP", "POSE_MAP", "TRAJECTORY", "SLAM_STATUS"}};

int main(int argc, char** argv) {
#ifdef __GLIBC__
  // Grids (submaps, loop-closure grid stacks) come and go for as long as the mapper runs:
  // blocks from 256 KB up are mapped on their own and given back to the system when freed.
  // glibc would otherwise raise this threshold to the largest block freed so far and keep
  // the grids of trimmed submaps in its heap (bench/mapper_memory).
  mallopt(M_MMAP_THRESHOLD, 256 * 1024);
#endif
  cairn::mapper::Outputs outputs;
  std::string load_state;
  return cairn::bus::runProcess(
      argc, argv, kInfo,
      [&](cairn::bus::Runtime& rt) {
        cairn::mapper::attachMapper(rt, rt.loadOptions<cairn::mapper::MapperProcessOptions>(), outputs, load_state);
      },
      [&](CLI::App& app) {
        app.add_option("--trajectory-out", outputs.trajectory_tum, "at the end, the optimised pose at every scan stamp (TUM)");
        app.add_option("--trajectory-frame", outputs.trajectory_frame,
                       "pose of base_link or of the lidar (base_link with process.lidar_mount_xyyaw) in --trajectory-out")
            ->check(CLI::IsMember({"base", "lidar"}));
        app.add_option("--map-out", outputs.map_yaml, "at the end, the map as map_server PGM+YAML (MAP.yaml, MAP.pgm)");
        app.add_option("--save-state", outputs.state, "at the end (offline) or shutdown (live), graph SLAM's full state (msgpack)");
        app.add_option("--constraints-out", outputs.constraints,
                       "at the end, graph SLAM's node-to-submap constraints (loop closures and local SLAM's), one line each");
        app.add_option("--load-state", load_state,
                       "continue mapping from a state saved by --save-state (the same path as --save-state: a "
                       "fresh start while it does not exist yet)");
        app.add_option("--checkpoint-every", outputs.checkpoint_every_s,
                       "also write --save-state every S seconds (wall time live, log time offline), atomically")
            ->check(CLI::PositiveNumber);
      });
}
