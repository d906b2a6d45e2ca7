#!/usr/bin/env python3
"""cairn-calibrate's blind campaign: seeded simulated logs of two rigs in two worlds, each
robot differing from its declared model by 0-3 effects at random magnitudes, run through
cairn-calibrate as a user would run it, and scored against the truth.

From the repository root (every command that runs logs is CPU-heavy: put it under
/work/bin/heavy, one chunk of seeds per command):

    bench/calib_campaign/campaign.py run --half tuning [--seeds 1-10]   # sim + cairn-calibrate
    bench/calib_campaign/campaign.py probe --half tuning                # slip detectability
    bench/calib_campaign/campaign.py transfer --half tuning             # --apply between logs of one robot
    bench/calib_campaign/campaign.py truth --seeds 13                   # the true patch on a tuning log
    bench/calib_campaign/campaign.py score --halves tuning,reporting    # table, JSON, SVG
    bench/calib_campaign/campaign.py smoke                              # ctest: 2 short logs

The seeds of the two halves are fixed below and were fixed before any log was run: the
tuning half is the only one looked at while choosing cairn-calibrate's defaults and rules;
the reporting half is run once, at the frozen code, and reported beside the tuning half.
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
import generator  # noqa: E402

HALVES = {"tuning": list(range(1, 41)), "reporting": list(range(41, 81)), "fresh": list(range(81, 121))}
# "fresh" (seeds 81-120, 16 clean by generator.effect_counts) was declared on 22 Dec 2026 before
# any of its logs was made, when the lidar_sweep rule changed after the reporting half (41-80) had
# been seen: it is run once, at the final code, with --final, and scored as the reporting half was.
BLIND = ("reporting", "fresh")
# Transfer pairs: a second log of the same simulated robot (same rig, world and effects),
# on a route and sim seed of its own; cairn-calibrate's patch from the first is scored on
# the second with --apply. Seed + 1000 names the second log. The pairs are the first
# TRANSFER_PAIRS seeds of each half whose robot has an effect and no slip region (a slip
# box is in the first log's map frame), chosen from the generator alone.
TRANSFER_PAIRS = 4
SIBLING_OFFSET = 1000


def transfer_seeds(half):
    out = []
    for seed in HALVES[half]:
        case = make_case(seed)
        if case.truth and "region_slip" not in case.truth:
            out.append(seed)
        if len(out) == TRANSFER_PAIRS:
            break
    return out


def sibling_of(case):
    return generator.draw(case.seed + SIBLING_OFFSET, len(case.injected), REPO, robot_of=case)


def parse_seeds(text):
    seeds = []
    for part in text.split(","):
        a, _, b = part.partition("-")
        seeds.extend(range(int(a), int(b or a) + 1))
    return seeds


def half_of(seed):
    for name, seeds in HALVES.items():
        if seed in seeds:
            return name
    raise SystemExit("seed %d is in no half" % seed)


def make_case(seed):
    half = half_of(seed)
    counts = generator.effect_counts(HALVES[half])
    return generator.draw(seed, counts[seed], REPO)


def yaml_dump(value, indent=0):
    """Enough YAML for a cairn-sim config (JSON is YAML; flow style keeps it short)."""
    return json.dumps(value, indent=1) + "\n"


def run_logged(cmd, console):
    start = time.time()
    with open(console, "w") as out:
        code = subprocess.call(cmd, stdout=out, stderr=subprocess.STDOUT, cwd=REPO)
    return code, time.time() - start


def case_json(case):
    return {"seed": case.seed, "rig": case.rig, "world": case.world, "route": case.route,
            "injected": case.injected, "truth": case.truth, "slip_box_world": case.slip_box_world,
            "slip_box_map": generator.slip_box_map(case), "initial_pose": case.initial_pose,
            "calib_config": generator.RIGS[case.rig]["calib_config"]}


def simulate(case, directory, build, duration_s):
    os.makedirs(directory, exist_ok=True)
    config = os.path.join(directory, "sim.yaml")
    with open(config, "w") as f:
        f.write(yaml_dump(case.sim))
    log = os.path.join(directory, "sim.lcmlog")
    code, seconds = run_logged([os.path.join(build, "bin", "cairn-sim"), "--config", config, "--duration",
                                str(duration_s), "-o", log], os.path.join(directory, "sim.txt"))
    if code != 0:
        raise SystemExit("cairn-sim failed for seed %d: see %s/sim.txt" % (case.seed, directory))
    return log, seconds


def calibrate(log, config, report, build, extra=()):
    code, seconds = run_logged([os.path.join(build, "bin", "cairn-calibrate"), "--log", log, "--config", config,
                                "--report", report] + list(extra), report + ".txt")
    return code, seconds


def run_case(case, work, build, duration_s, keep_log=False):
    directory = os.path.join(work, "logs", str(case.seed))
    done = os.path.join(directory, "result.json")
    if os.path.exists(done):
        return json.load(open(done))
    log, sim_s = simulate(case, directory, build, duration_s)
    report = os.path.join(directory, "report")
    config = generator.RIGS[case.rig]["calib_config"]
    code, cal_s = calibrate(log, config, report, build)
    result = {"case": case_json(case), "exit_code": code, "sim_s": sim_s, "calibrate_s": cal_s}
    if code == 0:
        result["report"] = json.load(open(os.path.join(report, "report.json")))
    if not keep_log:
        os.remove(log)
    with open(done, "w") as f:
        json.dump(result, f, indent=1)
    return result


def truth_patch(case):
    """The config patch of the true model (what a perfect calibration would write)."""
    rig = generator.RIGS[case.rig]
    declared_mount_x = 0.145 if case.rig == "mines" else 0.1
    t = case.truth
    patch = {}
    if "wheel_radii" in t:
        patch.setdefault("drivers/base.yaml", {}).update({
            "odometry.wheel_radius_left_m": 0.077 * t["wheel_radii"]["scale_left"],
            "odometry.wheel_radius_right_m": 0.077 * t["wheel_radii"]["scale_right"]})
    if "track_width" in t:
        patch.setdefault("drivers/base.yaml", {})["odometry.track_width_m"] = 0.33 * t["track_width"]["scale"]
    if "lidar_mount" in t:
        m = t["lidar_mount"]
        patch["mapper.yaml"] = {"process.lidar_mount_xyyaw": [declared_mount_x + m["offset_x_m"], m["offset_y_m"],
                                                              m["offset_yaw_rad"]]}
    lidar = {}
    if "lidar_time_offset" in t:
        lidar["driver.latency_correction_s"] = t["lidar_time_offset"]["offset_s"]
    if "range_scale" in t:
        lidar["revolution.range_scale"] = t["range_scale"]["scale"]
    if "range_bias" in t:
        lidar["revolution.range_bias_m"] = t["range_bias"]["bias_m"]
    if lidar:
        patch["drivers/lidar.yaml"] = lidar
    if "gyro_bias_scale" in t:
        patch["fusion.yaml"] = {"imu.gyro_bias_radps": t["gyro_bias_scale"]["bias_radps"],
                                "imu.gyro_scale": t["gyro_bias_scale"]["scale"]}
    calibrator = {}
    if "lidar_sweep" in t:
        calibrator["lidar_sweep.sweep_s"] = t["lidar_sweep"]["sweep_s"]
    if "region_slip" in t:
        calibrator["region_slip.slip_ratio"] = t["region_slip"]["slip_ratio"]
        calibrator["region_slip.box_xyxy_m"] = generator.slip_box_map(case)
    if calibrator:
        patch["cairn-calibrate"] = calibrator
    del rig
    return patch


def apply_patch(case, patch, name, work, build, duration_s):
    """cairn-calibrate --apply PATCH on the case's log (regenerated when deleted)."""
    directory = os.path.join(work, "logs", str(case.seed))
    out = os.path.join(directory, name)
    done = out + ".json"
    if os.path.exists(done):
        return json.load(open(done))
    log = os.path.join(directory, "sim.lcmlog")
    if not os.path.exists(log):
        log, _ = simulate(case, directory, build, duration_s)
    patch_path = out + "_patch.yaml"
    with open(patch_path, "w") as f:
        f.write(yaml_dump(patch))
    code, seconds = calibrate(log, generator.RIGS[case.rig]["calib_config"], out, build, ["--apply", patch_path])
    result = {"exit_code": code, "seconds": seconds}
    if code == 0:
        result["apply"] = json.load(open(os.path.join(out, "apply_report.json")))
    with open(done, "w") as f:
        json.dump(result, f, indent=1)
    return result


def command_probe(args):
    """Slip detectability: the slip refitted in the generator's box (--apply with slip 0
    there) on every log whose robot slips, and on the clean logs with a box drawn for them."""
    for seed in parse_seeds(args.seeds) if args.seeds else HALVES[args.half]:
        case = make_case(seed)
        if case.truth and "region_slip" not in case.truth:
            continue
        if not case.truth:  # a box on the clean log's route, as the generator would draw it
            import random
            case.slip_box_world = generator.slip_box(random.Random("probe-%d" % seed), case.sim["route"]["waypoints_xy_m"],
                                                     case.sim["route"]["speed_mps"], args.duration)
            if case.slip_box_world is None:
                continue
        patch = {"cairn-calibrate": {"region_slip.slip_ratio": 0.0,
                                     "region_slip.box_xyxy_m": generator.slip_box_map(case)}}
        result = apply_patch(case, patch, "probe_slip", args.work, args.build, args.duration)
        with open(os.path.join(args.work, "logs", str(seed), "probe_slip_box.json"), "w") as f:
            json.dump({"box_world": case.slip_box_world, "box_map": generator.slip_box_map(case)}, f)
        print("seed %3d: slip probe exit %d" % (seed, result["exit_code"]), flush=True)


def command_transfer(args):
    """The patch cairn-calibrate found on a pair's first log, scored on its second log."""
    for seed in transfer_seeds(args.half):
        case = make_case(seed)
        result = run_case(case, args.work, args.build, args.duration)
        if result["exit_code"] != 0:
            continue
        sibling = sibling_of(case)
        patch = os.path.join(args.work, "logs", str(seed), "report", "config_patch.yaml")
        directory = os.path.join(args.work, "logs", str(sibling.seed))
        done = os.path.join(directory, "transfer.json")
        if not os.path.exists(done):
            log, _ = simulate(sibling, directory, args.build, args.duration)
            code, seconds = calibrate(log, generator.RIGS[case.rig]["calib_config"], os.path.join(directory, "apply"),
                                      args.build, ["--apply", patch])
            out = {"pair": [seed, sibling.seed], "case": case_json(sibling), "exit_code": code, "seconds": seconds,
                   "patch_effects": [e["name"] for e in result["report"]["effects"]]}
            if code == 0:
                out["apply"] = json.load(open(os.path.join(directory, "apply", "apply_report.json")))
            os.remove(log)
            with open(done, "w") as f:
                json.dump(out, f, indent=1)
        print("pair %d -> %d done" % (seed, sibling.seed), flush=True)


def command_oracle(args):
    """The true model's patch scored on logs with effects that cairn-calibrate reported none
    for: could a calibration have halved their held-out error?"""
    for seed in parse_seeds(args.seeds) if args.seeds else HALVES[args.half]:
        case = make_case(seed)
        result = run_case(case, args.work, args.build, args.duration)
        if not case.truth or result.get("report", {}).get("effects"):
            continue
        r = apply_patch(case, truth_patch(case), "oracle", args.work, args.build, args.duration)
        print("seed %3d: oracle exit %d" % (seed, r["exit_code"]), flush=True)


def command_truth(args):
    """The true model's patch scored with --apply on tuning logs (SLAM re-run on the patched
    scans): what an effect the calibrator missed would have done. Tuning seeds only: a
    reporting log is never looked into while a rule may still change."""
    for seed in parse_seeds(args.seeds) if args.seeds else HALVES["tuning"]:
        if half_of(seed) != "tuning":
            raise SystemExit("truth: seed %d is a reporting seed" % seed)
        case = make_case(seed)
        if not case.truth:
            continue
        r = apply_patch(case, truth_patch(case), "truth_apply", args.work, args.build, args.duration)
        if r["exit_code"] != 0:
            print("seed %3d: --apply failed" % seed)
            continue
        a = r["apply"]
        s, g = a["scan_to_map"], a["slam_vs_ground_truth"]
        print("seed %3d: truth %s" % (seed, json.dumps(case.truth)))
        print("  scan-to-map RMS %.1f -> %.1f mm; SLAM ATE %.1f -> %.1f mm, heading %.3f -> %.3f deg" % (
            1e3 * s["declared"]["rms_m"], 1e3 * s["patched"]["rms_m"], 1e3 * g["declared"]["ate_rmse_m"],
            1e3 * g["patched"]["ate_rmse_m"], g["declared"]["ate_heading_rmse_deg"], g["patched"]["ate_heading_rmse_deg"]))
        for e in a["refitted_here"]:
            print("  refitted under the true model: %s %s +- %s" % (e["name"], e["model_parameters"], e["model_stddev"]))


def load_results(work, seeds):
    out = []
    for seed in seeds:
        path = os.path.join(work, "logs", str(seed), "result.json")
        if os.path.exists(path):
            out.append(json.load(open(path)))
    return out


def oracle_halves(work, row):
    """Whether the true model's patch halves the log's second-half heading or translation
    error (None: no oracle run)."""
    path = os.path.join(work, "logs", str(row["seed"]), "oracle.json")
    if not os.path.exists(path):
        return None
    a = json.load(open(path)).get("apply", {}).get("against_patched_slam", {})
    if not a:
        return None
    b, f = a["before"]["second_half"], a["after"]["second_half"]
    return (f["odometry_heading_rmse_deg"] <= 0.5 * b["odometry_heading_rmse_deg"] or
            f["odometry_translation_rmse_m"] <= 0.5 * b["odometry_translation_rmse_m"])


def previous_rows(args):
    """--previous CAMPAIGN_JSON: the scored rows, detectability and transfers of an earlier
    score of this campaign (its work directory gone), for the seeds this work directory has
    no result for. The earlier file's detectability (from its tuning half's clean logs) is
    then the one used: it was measured before the reporting half was run, and the tuning
    half's raw reports are not here to measure it again."""
    if not args.previous:
        return None
    prev = json.load(open(args.previous))
    for half, h in prev["halves"].items():
        if "not checked" in str(h["summary"].get("none_but_halvable", "")):
            raise SystemExit("%s: its %s half has logs without an oracle verdict" % (args.previous, half))
    return prev


def command_score(args):
    import campaign_report
    import scoring
    halves = args.halves.split(",")
    results = {h: load_results(args.work, HALVES[h]) for h in halves}
    prev = previous_rows(args)
    # Detectability comes from the tuning half's clean logs (measured, like every default,
    # without looking at the reporting half); the reporting half's own is shown beside it.
    if prev:
        floors = {tuple(k.split("|")): v for k, v in prev["noise_floors_used"].items()}
    else:
        floors = scoring.noise_floors(results.get("tuning", []))
    summaries, rows_by_half, out = {}, {}, {"halves": {}, "seeds": HALVES, "z_accept": scoring.Z_ACCEPT}
    if prev:
        out["previous"] = {"file": os.path.relpath(os.path.abspath(args.previous), REPO), "rows_from_it": {}}
    for half in halves:
        probes = {seed: {k: v for k, v in p.items()} for seed, p in
                  campaign_report.slip_probes(results[half], args.work).items()}
        scored = {r["case"]["seed"]: scoring.score_log(r, floors, probes) for r in results[half]}
        verdicts = {seed: oracle_halves(args.work, row) for seed, row in scored.items()}
        if prev and half in prev["halves"]:
            old = prev["halves"][half]
            halvable_before = set(old["summary"]["none_but_halvable_seeds"])
            taken = [r for r in old["logs"] if r["seed"] not in scored]
            for r in taken:
                scored[r["seed"]] = r
            for r in old["logs"]:  # every 'none' there had its oracle run; a log re-run here keeps it
                if verdicts.get(r["seed"]) is None:
                    verdicts[r["seed"]] = r["seed"] in halvable_before
            out["previous"]["rows_from_it"][half] = sorted(r["seed"] for r in taken)
        rows = [scored[seed] for seed in HALVES[half] if seed in scored]
        summary = scoring.summarize(rows)
        effect_rows = [r for r in rows if r["injected"] and r["named"] is not None]
        for key, figure in (("heading", "odometry_heading_rmse_deg"), ("translation", "odometry_translation_rmse_m")):
            summary[key + "_before_median"] = scoring.median([r["before"][figure] for r in effect_rows])
            summary[key + "_after_median"] = scoring.median([r["after"][figure] for r in effect_rows])
        halvable = [r["seed"] for r in effect_rows if not r["named"] and verdicts[r["seed"]]]
        unknown = [r["seed"] for r in effect_rows if not r["named"] and verdicts[r["seed"]] is None]
        summary["none_but_halvable"] = "%d%s" % (len(halvable), " (%d not checked)" % len(unknown) if unknown else "")
        summary["none_but_halvable_seeds"] = halvable
        # The probe's clean logs need no report: the rows taken from --previous count too.
        stubs = [{"case": {"seed": r["seed"], "truth": r["injected"]}} for r in rows if r["seed"] not in
                 {x["case"]["seed"] for x in results[half]}]
        summary["slip_probe_z_on_clean_logs"] = campaign_report.slip_noise(results[half] + stubs, args.work)
        slip_rows = [r["seed"] for r in rows if "region_slip" in r["injected"]]
        summary["slip_detectability_from_probe"] = [seed for seed in slip_rows if seed in probes]
        summary["slip_detectability_from_tuning_floor"] = [seed for seed in slip_rows if seed not in probes]
        summaries[half], rows_by_half[half] = summary, rows
        out["halves"][half] = {"summary": summary, "logs": rows,
                               "noise_floors": {"|".join(k): v for k, v in scoring.noise_floors(results[half]).items()},
                               "noise_floors_from_seeds": sorted(r["case"]["seed"] for r in results[half]
                                                                 if not r["case"]["truth"] and "report" in r)}
        if prev and half in prev["halves"]:
            out["halves"][half]["noise_floors_previous"] = prev["halves"][half]["noise_floors"]
    out["detectability_from"] = "tuning" if not prev else "tuning, as in %s" % out["previous"]["file"]
    out["noise_floors_used"] = {"|".join(k): v for k, v in floors.items()}
    os.makedirs(args.out, exist_ok=True)
    table = ["## Per effect", "", campaign_report.effect_table(summaries), "", "## Pooled", "",
             campaign_report.pooled_table(summaries), ""]
    for half in halves:
        table += ["## Logs, %s half" % half, "", campaign_report.log_table(rows_by_half[half]), ""]
    transfers = {}
    for half in halves:
        earlier = {tuple(t["pair"]): t for t in (prev or {}).get("transfer", {}).get(half, [])}
        for seed in transfer_seeds(half):
            path = os.path.join(args.work, "logs", str(seed + SIBLING_OFFSET), "transfer.json")
            if os.path.exists(path):
                transfers.setdefault(half, []).append(json.load(open(path)))
            elif (seed, seed + SIBLING_OFFSET) in earlier:
                transfers.setdefault(half, []).append(earlier[(seed, seed + SIBLING_OFFSET)])
    if transfers:
        table += ["## Transfer between logs of one robot (--apply)", "", campaign_report.transfer_table(transfers), ""]
        out["transfer"] = transfers
    floor_lines = ["## Detectability (z_accept %.1f x the RMS of the value fitted on the tuning half's clean logs)" %
                   scoring.Z_ACCEPT, "", "| rig | effect | parameter | noise floor | detectability |", "|---|---|---|---|---|"]
    for (rig, effect, parameter), v in sorted(floors.items()):
        floor_lines.append("| %s | %s | %s | %.3g | %.3g |" % (rig, effect, parameter, v, scoring.Z_ACCEPT * v))
    table += floor_lines
    for half in halves:
        s_ = summaries[half]
        z = s_["slip_probe_z_on_clean_logs"]
        table += ["", "%s half: region_slip detectability from the slip probe (its own box) for seeds %s, from the "
                  "tuning half's clean-log floor for seeds %s; the probe's slip on %d clean logs: RMS %s of its own "
                  "sigma" % (half, compact(s_["slip_detectability_from_probe"]),
                             compact(s_["slip_detectability_from_tuning_floor"]), len(z),
                             "%.2f" % scoring.rms(z) if z else "-")]
    if prev:
        table += ["", "Rows of seeds %s taken from `%s` (scored there; their logs are not in this work directory); "
                  "detectability as there." % ("; ".join("%s %s" % (h, compact(s)) for h, s in
                                                         out["previous"]["rows_from_it"].items()),
                                               out["previous"]["file"])]
    with open(os.path.join(args.out, "campaign.md"), "w") as f:
        f.write("\n".join(table) + "\n")
    with open(os.path.join(args.out, "campaign.json"), "w") as f:
        json.dump(out, f, indent=1)
    campaign_report.svg(rows_by_half, os.path.join(args.out, "campaign.svg"))
    print(campaign_report.effect_table(summaries))
    print()
    print(campaign_report.pooled_table(summaries))
    print("\nwritten: %s/campaign.{md,json,svg}" % args.out)


def compact(seeds):
    """[1, 2, 3, 5] -> '1-3, 5'"""
    parts, start = [], None
    for i, s in enumerate(seeds):
        if start is None:
            start = s
        if i + 1 == len(seeds) or seeds[i + 1] != s + 1:
            parts.append(str(start) if start == s else "%d-%d" % (start, s))
            start = None
    return ", ".join(parts) or "none"


def command_smoke(args):
    """ctest: two short logs through the whole pipeline (sim, cairn-calibrate, --apply,
    scoring): a clean one that must report nothing, and one whose track is 6 % wider,
    which must be named, recovered within 3 sigma and transferred."""
    import scoring
    work = args.work
    shutil.rmtree(work, ignore_errors=True)
    results = []
    clean = generator.draw(1, 0, REPO)
    wide = generator.draw(2, 0, REPO)
    wide.rig = clean.rig = "mines"
    for case in (clean, wide):
        case.sim["extends"] = "%s/%s" % (REPO, generator.RIGS["mines"]["sim_config"])
        case.sim["world"]["segments_file"] = "%s/%s" % (REPO, generator.WORLDS["warehouse"])
        case.sim["route"] = {"waypoints_xy_m": [[2, 2], [13.5, 2], [13.5, 12], [2, 12]], "closed": True, "laps": 5,
                             "speed_mps": 0.6, "lookahead_m": 0.6, "max_yaw_rate_radps": 1.0}
        case.sim["initial_pose_xyyaw"] = case.initial_pose = [2.0, 2.0, 0.0]
        case.world, case.route = "warehouse", "west_block"
    wide.sim["effects"] = {"track_width_scale": 1.06}
    wide.truth, wide.injected = {"track_width": {"scale": 1.06}}, ["track_width"]
    failures = []
    for case in (clean, wide):
        directory = os.path.join(work, "logs", str(case.seed))
        log, _ = simulate(case, directory, args.build, args.duration)
        code, _ = calibrate(log, "configs/calib/mines_ci", os.path.join(directory, "report"), args.build)
        if code != 0:
            raise SystemExit("cairn-calibrate failed: see %s/report.txt" % directory)
        result = {"case": case_json(case), "exit_code": code,
                  "report": json.load(open(os.path.join(directory, "report", "report.json")))}
        results.append(result)
    rows = [scoring.score_log(r, {}, {}) for r in results]
    if rows[0]["named"]:
        failures.append("the clean log named %s" % rows[0]["named"])
    if rows[1]["named"] != ["track_width"]:
        failures.append("the wide-track log named %s, not track_width" % rows[1]["named"])
    for p in rows[1]["parameters"]:
        if p["z"] is None or abs(p["z"]) > 3.0:
            failures.append("track width %s, true %s, %s sigma off" % (p["estimate"], p["true"], p["z"]))
    # Transfer: the wide-track log's patch on the clean log (another robot) must make it worse.
    patch = os.path.join(work, "logs", "2", "report", "config_patch.yaml")
    code, _ = calibrate(os.path.join(work, "logs", "1", "sim.lcmlog"), "configs/calib/mines_ci",
                        os.path.join(work, "apply"), args.build, ["--apply", patch])
    if code != 0:
        raise SystemExit("cairn-calibrate --apply failed: see %s/apply.txt" % work)
    a = json.load(open(os.path.join(work, "apply", "apply_report.json")))["against_patched_slam"]
    if not a["after"]["all"]["odometry_heading_rmse_deg"] > a["before"]["all"]["odometry_heading_rmse_deg"]:
        failures.append("a 6 %% track patch did not worsen the heading of a robot without it: %s" % a)
    summary = scoring.summarize(rows)
    print(json.dumps({"named": [r["named"] for r in rows], "parameters": rows[1]["parameters"],
                      "recall": summary["per_effect"]["track_width"]["recall"]}, indent=1))
    if failures:
        raise SystemExit("smoke: " + "; ".join(failures))
    shutil.rmtree(work, ignore_errors=True)
    print("smoke: ok")


def command_run(args):
    seeds = parse_seeds(args.seeds) if args.seeds else HALVES[args.half]
    fresh = [s for s in seeds if s in HALVES["fresh"]]
    if fresh and not args.final:
        raise SystemExit("seeds %s are the fresh block: run it only at the final code, with --final" % compact(fresh))
    for seed in seeds:
        case = make_case(seed)
        start = time.time()
        result = run_case(case, args.work, args.build, args.duration)
        named = [e["name"] for e in result.get("report", {}).get("effects", [])]
        print("seed %3d %-5s %-9s %-20s %.0f s: exit %d%s" % (
            seed, case.rig, case.world, case.route, time.time() - start, result["exit_code"],
            "" if half_of(seed) in BLIND else "; injected %s; named %s" % (case.injected, named)), flush=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default=os.path.join(REPO, "build"))
    parser.add_argument("--work", default=os.path.join(REPO, "build", "bench", "calib_campaign"))
    parser.add_argument("--duration", type=float, default=generator.DURATION_S)
    sub = parser.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run")
    run.add_argument("--half", choices=sorted(HALVES), default="tuning")
    run.add_argument("--seeds")
    run.add_argument("--final", action="store_true", help="the code is final: the fresh block (81-120) may run")
    for name in ("probe", "oracle", "transfer"):
        p = sub.add_parser(name)
        p.add_argument("--half", choices=sorted(HALVES), default="tuning")
        p.add_argument("--seeds")
    truth = sub.add_parser("truth")
    truth.add_argument("--seeds")
    sub.add_parser("smoke")
    score = sub.add_parser("score")
    score.add_argument("--halves", default="tuning")
    score.add_argument("--out", default=None)
    score.add_argument("--previous", help="an earlier campaign.json: its rows for the seeds not in --work, "
                       "and its detectability")
    args = parser.parse_args()
    if args.command == "score" and args.out is None:
        args.out = args.work
    args.build = os.path.abspath(args.build)
    args.work = os.path.abspath(args.work)
    {"run": command_run, "probe": command_probe, "oracle": command_oracle, "score": command_score, "transfer": command_transfer,
     "smoke": command_smoke, "truth": command_truth}[args.command](args)


if __name__ == "__main__":
    main()
