#!/usr/bin/env python3
"""Scores cairn-localizer runs over a whole benchmark log on a map of its first half.

For each run (a TUM export of POSE_LOCALIZED plus the localizer's output log) it scores the
Kuemmerle relations with `cairn-eval relations --lookup nearest` over:
  all          every relation
  first half   both stamps inside the mapped first half
  second half  both stamps after it (the part the map was not made from)
  second, in map   second-half relations whose reference poses both lie in the map's free
               space (the reference is the graph mapper's trajectory over the whole log,
               rigidly aligned to the first-half map on the first half's stamps)
and reports coverage (relations scored / relations in the split: a relation whose stamps
have no pose within the tolerance is counted as missing), the lost episodes and the time
spent lost from LOCALIZATION_STATUS, and CPU time per update and per second of log (process
CPU time minus that of a same-log run that never initialises, over the updates or the log's
duration).

Prints a Markdown table and writes JSON. Standard library only.
"""
import argparse
import bisect
import json
import math
import os
import struct
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from lcmlog import log_events  # noqa: E402
from trajectory import read_tum  # noqa: E402


class Decoder:
    """LCM's big-endian encoding, after the 8-byte type fingerprint."""

    def __init__(self, data):
        self.data, self.at = data, 8

    def get(self, fmt):
        (value,) = struct.unpack_from(">" + fmt, self.data, self.at)
        self.at += struct.calcsize(">" + fmt)
        return value

    def string(self):
        n = self.get("i")
        value = self.data[self.at:self.at + n - 1].decode()
        self.at += n
        return value


def decode_status(data):
    """cairn.localization_status_t (lcmtypes/localization_status_t.lcm), in field order."""
    d = Decoder(data)
    s = {"utime": d.get("q"), "algorithm": d.string(), "state": d.string(), "problem": d.string(),
         "lost": bool(d.get("b")), "stale": bool(d.get("b")), "num_particles": d.get("i"),
         "score": d.get("d"), "position_std_m": d.get("d"), "yaw_std_rad": d.get("d")}
    for key in ("num_scans", "num_updates", "num_bad_scans", "num_rejected_initial_poses", "num_recoveries"):
        s[key] = d.get("i")
    s["num_random_particles"] = d.get("q")
    return s


def status_summary(log, channel="LOCALIZATION_STATUS"):
    """Lost episodes (entering lost/global from tracking), the fraction of log time lost and the
    fraction not lost but stale (the last scan unused: no valid beams, or taken off the map)."""
    statuses = [decode_status(data) for _, ch, data in log_events(log) if ch == channel]
    if not statuses:
        return {"status_messages": 0}
    episodes, lost_s, stale_s, total_s = 0, 0.0, 0.0, 0.0
    for a, b in zip(statuses, statuses[1:]):
        dt = (b["utime"] - a["utime"]) * 1e-6
        total_s += dt
        if a["lost"]:
            lost_s += dt
        elif a["stale"]:
            stale_s += dt
        if b["lost"] and not a["lost"]:
            episodes += 1
    last = statuses[-1]
    return {"status_messages": len(statuses), "log_s": total_s, "lost_episodes": episodes,
            "lost_fraction": lost_s / total_s if total_s > 0 else 0.0,
            "stale_fraction": stale_s / total_s if total_s > 0 else 0.0, "final_state": last["state"],
            "num_scans": last["num_scans"], "num_updates": last["num_updates"],
            "num_bad_scans": last["num_bad_scans"], "num_recoveries": last["num_recoveries"]}


def read_relations(path):
    with open(path) as f:
        return [line for line in f if line.strip() and not line.startswith("#")]


def read_map(yaml_path):
    """map_server YAML + binary PGM: resolution, origin, width, height and pixels (row 0 at the top)."""
    keys = {}
    with open(yaml_path) as f:
        for line in f:
            k, _, v = line.partition(":")
            keys[k.strip()] = v.strip()
    origin = [float(x) for x in keys["origin"].strip("[]").split(",")]
    image = os.path.join(os.path.dirname(yaml_path), keys["image"])
    with open(image, "rb") as f:
        data = f.read()
    fields, i = [], 0
    while len(fields) < 4:
        while data[i:i + 1].isspace():
            i += 1
        if data[i:i + 1] == b"#":
            while data[i:i + 1] != b"\n":
                i += 1
            continue
        j = i
        while not data[j:j + 1].isspace():
            j += 1
        fields.append(data[i:j])
        i = j
    width, height = int(fields[1]), int(fields[2])
    pixels = data[i + 1:i + 1 + width * height]
    free_thresh = float(keys.get("free_thresh", 0.196))
    return {"resolution": float(keys["resolution"]), "origin": origin, "width": width, "height": height,
            "pixels": pixels, "free_pixel": int(math.ceil(255 * (1.0 - free_thresh)))}


def is_free(m, x, y):
    cx = int(math.floor((x - m["origin"][0]) / m["resolution"]))
    cy = int(math.floor((y - m["origin"][1]) / m["resolution"]))
    if not (0 <= cx < m["width"] and 0 <= cy < m["height"]):
        return False
    return m["pixels"][(m["height"] - 1 - cy) * m["width"] + cx] >= m["free_pixel"]


def nearest(poses, stamps, t, tolerance):
    i = bisect.bisect_left(stamps, t)
    best = None
    for j in (i - 1, i):
        if 0 <= j < len(poses) and abs(stamps[j] - t) <= tolerance:
            if best is None or abs(stamps[j] - t) < abs(best[0] - t):
                best = poses[j]
    return best


def align(reference, target, tolerance=0.002):
    """The SE(2) transform taking reference positions onto target positions at shared stamps."""
    stamps = [p[0] for p in reference]
    pairs = [(nearest(reference, stamps, p[0], tolerance), p) for p in target]
    pairs = [(r, t) for r, t in pairs if r]
    if len(pairs) < 3:
        return None
    n = len(pairs)
    rx, ry = sum(r[1] for r, _ in pairs) / n, sum(r[2] for r, _ in pairs) / n
    tx, ty = sum(t[1] for _, t in pairs) / n, sum(t[2] for _, t in pairs) / n
    a = sum((r[1] - rx) * (t[1] - tx) + (r[2] - ry) * (t[2] - ty) for r, t in pairs)
    b = sum((r[1] - rx) * (t[2] - ty) - (r[2] - ry) * (t[1] - tx) for r, t in pairs)
    th = math.atan2(b, a)
    c, s = math.cos(th), math.sin(th)
    dx, dy = tx - (c * rx - s * ry), ty - (s * rx + c * ry)

    def apply(p):
        return (p[0], c * p[1] - s * p[2] + dx, s * p[1] + c * p[2] + dy, p[3] + th)

    residual = sum(math.hypot(apply(r)[1] - t[1], apply(r)[2] - t[2]) for r, t in pairs) / n
    return apply, residual, n


def evaluate(eval_bin, tum, relations_lines, tolerance):
    if not relations_lines:
        return {"relations": 0}
    with tempfile.NamedTemporaryFile("w", suffix=".relations", delete=False) as f:
        f.writelines(relations_lines)
        path = f.name
    try:
        out = subprocess.run([eval_bin, "relations", "--trajectory", tum, "--relations", path, "--lookup", "nearest",
                              "--tolerance", str(tolerance), "--json"], check=True, capture_output=True, text=True)
    finally:
        os.unlink(path)
    j = json.loads(out.stdout)
    used = j["used"]
    r = {"relations": len(relations_lines), "used": used, "missing": j["missing"],
         "coverage": used / len(relations_lines)}
    if used:
        for key in ("translation_m", "rotation_deg"):
            r[key] = {k: j[key][k] for k in ("mean", "std", "max")}
    return r


def cpu_seconds(path):
    """user + sys from a `/usr/bin/time -f '%U %S %e'` line."""
    with open(path) as f:
        user, system, wall = (float(x) for x in f.read().split()[-3:])
    return user + system, wall


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--name", required=True)
    ap.add_argument("--dir", required=True, help="run directory: RUN.tum, RUN.lcmlog, RUN.time for each run")
    ap.add_argument("--runs", nargs="+", required=True)
    ap.add_argument("--baseline-time", help="the /usr/bin/time output of the never-initialised run")
    ap.add_argument("--relations", required=True)
    ap.add_argument("--t-half", type=float, required=True, help="last stamp (s) of the mapped first half")
    ap.add_argument("--map", required=True, help="the first-half map (YAML)")
    ap.add_argument("--first-half-trajectory", required=True, help="the mapper's trajectory over the first half (TUM)")
    ap.add_argument("--reference", help="a trajectory over the whole log (TUM), for the in-map split")
    ap.add_argument("--eval", required=True, help="cairn-eval binary")
    ap.add_argument("--tolerance", type=float, default=0.001)
    ap.add_argument("--json", required=True)
    args = ap.parse_args()

    relations = read_relations(args.relations)
    first = [r for r in relations if max(float(x) for x in r.split()[:2]) <= args.t_half]
    second = [r for r in relations if min(float(x) for x in r.split()[:2]) > args.t_half]
    splits = {"all": relations, "first_half": first, "second_half": second}
    result = {"name": args.name, "t_half_s": args.t_half, "relations": len(relations), "runs": {}}

    if args.reference and os.path.exists(args.reference):
        reference = read_tum(args.reference)
        fit = align(reference, read_tum(args.first_half_trajectory))
        if fit:
            apply, residual, n = fit
            m = read_map(args.map)
            ref = [apply(p) for p in reference]
            stamps = [p[0] for p in ref]

            def in_map(t):
                p = nearest(ref, stamps, t, 0.05)
                return p is not None and is_free(m, p[1], p[2])

            in_map_second = [r for r in second if all(in_map(float(x)) for x in r.split()[:2])]
            splits["second_half_in_map"] = in_map_second
            later = [p for p in ref if p[0] > args.t_half]
            result["reference"] = {"trajectory": args.reference, "alignment_residual_m": residual, "aligned_poses": n,
                                   "second_half_poses_in_map": sum(is_free(m, p[1], p[2]) for p in later) / len(later)}

    baseline_cpu = cpu_seconds(args.baseline_time)[0] if args.baseline_time else 0.0
    result["baseline_cpu_s"] = baseline_cpu
    for run in args.runs:
        base = os.path.join(args.dir, run)
        r = {"splits": {k: evaluate(args.eval, base + ".tum", v, args.tolerance) for k, v in splits.items()}}
        r["status"] = status_summary(base + ".lcmlog")
        if os.path.exists(base + ".time"):
            cpu, wall = cpu_seconds(base + ".time")
            updates = r["status"].get("num_updates", 0)
            r["cpu_s"], r["wall_s"] = cpu, wall
            if updates:
                r["cpu_ms_per_update"] = 1e3 * (cpu - baseline_cpu) / updates
            if r["status"].get("log_s"):
                r["cpu_per_log_second"] = (cpu - baseline_cpu) / r["status"]["log_s"]
        result["runs"][run] = r
    with open(args.json, "w") as f:
        json.dump(result, f, indent=2, sort_keys=True)

    def cell(s):
        if not s.get("used"):
            return f"– (0 / {s['relations']})"
        t, a = s["translation_m"], s["rotation_deg"]
        return f"{t['mean']:.3f} ± {t['std']:.3f} m, {a['mean']:.2f}° ({100 * s['coverage']:.0f}% of {s['relations']})"

    print(f"| {args.name} run | all relations | first half | second half | second half, in map | lost episodes (time lost, stale) | CPU ms/update (CPU s per log s) |")
    print("|---|---|---|---|---|---|---|")
    for run, r in result["runs"].items():
        s, st = r["splits"], r["status"]
        in_map = cell(s["second_half_in_map"]) if "second_half_in_map" in s else "–"
        lost = (f"{st.get('lost_episodes', 0)} ({100 * st.get('lost_fraction', 0.0):.0f}%, "
                f"{100 * st.get('stale_fraction', 0.0):.0f}%)")
        cpu = f"{r['cpu_ms_per_update']:.2f} ({r.get('cpu_per_log_second', 0.0):.3f})" if "cpu_ms_per_update" in r else "–"
        print(f"| {run} | {cell(s['all'])} | {cell(s['first_half'])} | {cell(s['second_half'])} | {in_map} | {lost} | {cpu} |")
    if "reference" in result:
        ref = result["reference"]
        print(f"\nsecond half: {100 * ref['second_half_poses_in_map']:.0f}% of the reference poses lie in the first-half map's "
              f"free space (reference aligned with {ref['alignment_residual_m']:.3f} m mean residual)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
