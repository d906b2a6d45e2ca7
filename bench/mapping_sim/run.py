#!/usr/bin/env python3
"""Graph SLAM in simulation: ATE and loop-closure precision against cairn-sim's ground truth.

    bench/mapping_sim/run.py [--build BUILD_DIR] [--duration 250] [--preset NAME=CONFIG ...]
    (from the repo root; JSON goes to BUILD/bench/mapping_sim.json)

For each sim preset: cairn-sim writes a log; cairn-mapper (configs/mapper/sim.yaml) maps it
offline three times, writing --constraints-out: on the raw LIDAR_SCAN (motion distortion as
the lidar delivers it) with its own de-skew off (mapper_raw_no_deskew.yaml), on the raw
LIDAR_SCAN de-skewed by cairn-mapper itself (process.deskew, the default), and on the
SCAN_FILTERED of cairn-feature-extractor with de-skewing only
(bench/feature_extractor/deskew_only.yaml). Each row: accepted
loop closures, precision (share whose error against ground truth is under 0.2 m and 2 deg,
closure_precision.py, through the submap's first node), ATE against GROUND_TRUTH
(cairn-eval ate; also of the raw wheel odometry at the scan stamps), local SLAM latency median/p99 (the mapper's summary, wall clock, so load
on the machine inflates it) and the mapper's CPU time. A second table scores each run's final
map (cairn-mapper --map-out) with cairn-eval map against the simulator's world (--sim-config: the
world rasterised at the map's resolution): occupied-cell precision / recall / observed recall at
2 cells with the map's frame at the config's initial pose (where cairn-mapper's map frame starts),
then again with the map placed by the trajectory's ATE alignment (cairn-eval ate's T_gt_est, fitted
on the trajectory, not on the map: the map's own consistency, apart from a turn of its whole frame),
with the mean distance of matched cells and the wall slope error; and without ground truth wall
straightness, opposite-wall parallelism and the blurred (doubled-wall) share, with the rasterised
world's own straightness beside it.
"""

import argparse
import json
import math
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import closure_precision  # noqa: E402

DEFAULT_PRESETS = [("default", "configs/sim.yaml"), ("wheel_radius", "configs/sim/wheel_radius.yaml"),
                   ("loops_0.9mps", "bench/mapping_sim/loops.yaml")]
INPUTS = [("raw", "bench/mapping_sim/mapper_raw_no_deskew.yaml", None),
          ("raw, mapper de-skew", "configs/mapper/sim.yaml", None),
          ("deskewed", "bench/feature_extractor/mapper_scan_filtered.yaml", "bench/feature_extractor/deskew_only.yaml")]


def run(cmd):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0:
        sys.exit(f"{' '.join(cmd)}: exit {r.returncode}\n{r.stdout[-3000:]}")
    return r.stdout


def timed(cmd, time_path):
    out = run(["/usr/bin/time", "-v", "-o", time_path] + cmd)
    timing = open(time_path).read()
    user = float(re.search(r"User time \(seconds\): ([\d.]+)", timing).group(1))
    system = float(re.search(r"System time \(seconds\): ([\d.]+)", timing).group(1))
    peak_mb = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", timing).group(1)) / 1024
    return out, user + system, peak_mb


def ate(bin_dir, trajectory, truth):
    out = run([f"{bin_dir}/cairn-eval", "ate", "--trajectory", trajectory, "--ground-truth", truth])
    m = re.search(r"ATE rmse ([\d.]+) m, heading rmse ([\d.]+) deg", out)
    return float(m.group(1)), float(m.group(2))


def ate_alignment(bin_dir, trajectory, truth):
    """T_gt_est (x, y, yaw rad) of cairn-eval ate."""
    return json.loads(run([f"{bin_dir}/cairn-eval", "ate", "--trajectory", trajectory, "--ground-truth", truth,
                           "--json"]))["T_gt_est"]


def map_quality(bin_dir, map_yaml, sim_config, T_gt_map=None):
    cmd = [f"{bin_dir}/cairn-eval", "map", "--map", map_yaml, "--sim-config", sim_config, "--json"]
    if T_gt_map is not None:
        cmd += ["--T-gt-map", repr(T_gt_map[0]), repr(T_gt_map[1]), repr(math.degrees(T_gt_map[2]))]
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        sys.exit(f"{' '.join(cmd)}: exit {r.returncode}\n{r.stderr[-3000:]}")
    sys.stderr.write(r.stderr)
    return json.loads(r.stdout)


def map_row(name, input_name, start, q):
    o, w, t, s = q["occupancy"], q["walls"], q["truth_walls"], q["slope_error"]
    p, o0 = w["parallelism"], start["occupancy"]
    return (f"| {name} | {input_name} | {o0['precision']:.4f} / {o0['recall']:.4f} / {o0['observed_recall']:.4f} | "
            f"{o['precision']:.4f} / {o['recall']:.4f} / {o['observed_recall']:.4f} | "
            f"{1000 * o['mean_error_m']:.1f} | {s['walls']['rms_deg']:.3f} / {s['walls']['max_deg']:.2f} | "
            f"{w['walls']} | {1000 * w['straightness_rms_m']:.1f} ({1000 * t['straightness_rms_m']:.1f}) | "
            f"{p['mean_deg']:.2f} / {p['max_deg']:.2f} ({p['count']}) | {w['doubled_pairs']} | {100 * w['blurred_share']:.2f} |")


MAP_HEADER = ("| sim preset | mapper input | start frame: precision / recall / observed recall (2 cells) | "
              "ATE-aligned: precision / recall / observed recall | mean error (mm) | slope error rms / max (°) | walls | "
              "straightness rms, mm (world) | parallelism mean / max ° (pairs) | doubled pairs | blurred (%) |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default=os.environ.get("BUILD_DIR", "build"))
    parser.add_argument("--duration", type=float, default=250.0)
    parser.add_argument("--preset", action="append", help="NAME=SIM_CONFIG (repeatable; default: three presets)")
    args = parser.parse_args()
    presets = [tuple(p.split("=", 1)) for p in args.preset] if args.preset else DEFAULT_PRESETS
    bin_dir = f"{args.build}/bin"
    rows = []
    print(f"| sim preset ({args.duration:g} s) | mapper input | loop closures (dropped) | precision (<0.2 m, <2°) | "
          "closure error median / max (m) | wheel odometry ATE (m) | ATE rmse (m) | heading rmse (°) | local SLAM median / p99 (ms) | "
          "mapper CPU (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory(prefix="cairn_mapping_sim_") as tmp:
        for name, sim_config in presets:
            log, truth = f"{tmp}/{name}.lcmlog", f"{tmp}/{name}.gt.tum"
            run([f"{bin_dir}/cairn-sim", "--config", sim_config, "--duration", str(args.duration), "-o", log])
            run([f"{bin_dir}/cairn-trajectory", log, "--channel", "GROUND_TRUTH", "-o", truth])
            odometry = f"{tmp}/{name}.odom.tum"
            run([f"{bin_dir}/cairn-trajectory", log, "--channel", "ODOM_WHEEL", "--at", "LIDAR_SCAN", "-o", odometry])
            odometry_ate_m, _ = ate(bin_dir, odometry, truth)
            for input_name, mapper_config, extractor_config in INPUTS:
                mapper_in = log
                if extractor_config:
                    mapper_in = f"{tmp}/{name}.fe.lcmlog"
                    run([f"{bin_dir}/cairn-feature-extractor", "--config", extractor_config, "--offline", log,
                         "--copy-input", "-o", mapper_in])
                base = f"{tmp}/{name}.{input_name.replace(', ', '_').replace(' ', '_')}"
                out, cpu_s, peak_mb = timed([f"{bin_dir}/cairn-mapper", "--config", mapper_config, "--offline", mapper_in,
                                             "-o", f"{base}.out.lcmlog", "--trajectory-out", f"{base}.tum",
                                             "--constraints-out", f"{base}.constraints", "--map-out", f"{base}.map.yaml"],
                                            f"{base}.time.txt")
                m = re.search(r"local SLAM per scan median ([\d.]+) ms, p99 ([\d.]+) ms", out)
                median_ms, p99_ms = float(m.group(1)), float(m.group(2))
                ate_m, heading_deg = ate(bin_dir, f"{base}.tum", truth)
                p = closure_precision.evaluate(f"{base}.constraints", truth, 0.2, 2.0)
                start_frame = map_quality(bin_dir, f"{base}.map.yaml", sim_config)
                T_gt_map = ate_alignment(bin_dir, f"{base}.tum", truth)
                quality = map_quality(bin_dir, f"{base}.map.yaml", sim_config, T_gt_map)
                a = p["anchor"]
                rows.append({"preset": name, "sim_config": sim_config, "duration_s": args.duration, "input": input_name,
                             "mapper_config": mapper_config, "feature_extractor_config": extractor_config,
                             "loop_closures": p["num_loop_closures"], "loop_closures_dropped": p["num_dropped"],
                             "checked": p["num_checked"],
                             "precision": a["precision"], "correct": a["correct"],
                             "closure_error_m_median": a["error_m_median"], "closure_error_m_max": a["error_m_max"],
                             "closure_error_deg_median": a["error_deg_median"], "closure_error_deg_max": a["error_deg_max"],
                             "precision_nearest_member": p["nearest"]["precision"],
                             "residual_m_max_correct": a["residual_m_max_correct"],
                             "residual_m_min_wrong": a["residual_m_min_wrong"],
                             "wheel_odometry_ate_rmse_m": odometry_ate_m, "ate_rmse_m": ate_m, "heading_rmse_deg": heading_deg,
                             "local_slam_median_ms": median_ms, "local_slam_p99_ms": p99_ms,
                             "mapper_cpu_s": cpu_s, "peak_rss_mb": peak_mb,
                             "map_quality": {k: quality[k] for k in ("occupancy", "slope_error", "walls", "truth_walls",
                                                                      "options", "T_gt_map")},
                             "map_quality_start_frame": {k: start_frame[k] for k in ("occupancy", "slope_error", "T_gt_map")},
                             "wrong_closures": [c for c in p["closures"]
                                                if not (c["anchor_error_m"] < 0.2 and c["anchor_error_deg"] < 2.0)]})
                print(f"| {name} | {input_name} | {p['num_loop_closures']} ({p['num_dropped']}) | {100 * a['precision']:.1f}% "
                      f"({a['correct']}/{p['num_checked']}) | {a['error_m_median']:.3f} / {a['error_m_max']:.3f} | "
                      f"{odometry_ate_m:.4f} | {ate_m:.4f} | {heading_deg:.3f} | {median_ms:.2f} / {p99_ms:.2f} | {cpu_s:.1f} |", flush=True)
    print("\nFinal map against the simulator's world (cairn-eval map --sim-config):\n" + MAP_HEADER)
    for r in rows:
        print(map_row(r["preset"], r["input"], r["map_quality_start_frame"], r["map_quality"]))
    os.makedirs(f"{args.build}/bench", exist_ok=True)
    json_path = f"{args.build}/bench/mapping_sim.json"
    with open(json_path, "w") as f:
        json.dump({"duration_s": args.duration, "thresholds": {"translation_m": 0.2, "rotation_deg": 2.0}, "rows": rows},
                  f, indent=1)
    print(f"JSON: {json_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
