#!/usr/bin/env python3
"""Loop-closure precision of cairn-mapper against a simulator's ground truth.

    closure_precision.py CONSTRAINTS GROUND_TRUTH.tum [--max-translation-m 0.2] [--max-rotation-deg 2]
                         [--json OUT.json] [--list]

CONSTRAINTS is `cairn-mapper --constraints-out`: every node-to-submap constraint, `loop` for
an accepted loop closure and `local` for local SLAM's (the node went into the submap), each
with T_submap_node. GROUND_TRUTH is `cairn-trajectory SIM.lcmlog --channel GROUND_TRUTH`.

A submap's frame is local SLAM's frame moved to its first node's sensor position, so the
truth of a closure (submap s, node n) goes through a member node m of s, whose local
constraint T_submap_m is local SLAM's:
    measured T_m_n = T_submap_m^-1 * T_submap_n(closure)
    true     T_m_n = GT(t_m)^-1 * GT(t_n)     (ground truth interpolated at the scan stamps)
The error is measured^-1 * true: its translation norm and |yaw|. Two members are reported:
  anchor  - the submap's first node, which fixes the submap frame (the primary check);
  nearest - the member nearest the closed node in the submap frame (local SLAM's drift
            inside the submap left out: what the closure matched against was drawn there).
A closure counts as correct when its error is under both thresholds.
"""

import argparse
import bisect
import json
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import trajectory  # noqa: E402
from trajectory import between, wrap  # noqa: E402


def read_tum(path):
    """Stamps and poses (x, y, yaw wrapped to (-pi, pi]) of a TUM file."""
    poses = trajectory.read_tum(path)
    return [p[0] for p in poses], [(p[1], p[2], wrap(p[3])) for p in poses]


class Truth:
    def __init__(self, path, max_gap_s=0.1):
        self.stamps, self.poses = read_tum(path)
        self.max_gap_s = max_gap_s

    def at(self, t):
        k = bisect.bisect_left(self.stamps, t)
        if k < len(self.stamps) and abs(self.stamps[k] - t) < 1e-9:
            return self.poses[k]
        if k == 0 or k == len(self.stamps):  # before the first or after the last truth: the nearest, if close
            j = 0 if k == 0 else k - 1
            return self.poses[j] if self.stamps and abs(self.stamps[j] - t) <= self.max_gap_s else None
        t0, t1 = self.stamps[k - 1], self.stamps[k]
        if t1 - t0 > self.max_gap_s:
            return None
        u = (t - t0) / (t1 - t0)
        a, b = self.poses[k - 1], self.poses[k]
        return (a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1]), wrap(a[2] + u * wrap(b[2] - a[2])))


def read_constraints(path):
    """Loop closures, local constraints by submap, and the number of closures the mapper dropped
    (its header's "N dropped." line; None when the file has no such line)."""
    loops, members, dropped = [], {}, None
    with open(path) as f:
        for line in f:
            parts = line.split()
            m = re.search(r"(\d+) dropped\.$", line.strip()) if line.startswith("#") else None
            if m:
                dropped = int(m.group(1))
            if not parts or parts[0].startswith("#"):
                continue
            kind, submap, node, utime = parts[0], int(parts[1]), int(parts[2]), int(parts[3])
            record = {"submap": submap, "node": node, "t": utime * 1e-6,
                      "pose": (float(parts[4]), float(parts[5]), float(parts[6])), "score": float(parts[7]),
                      "residual_m": float(parts[8]), "residual_deg": float(parts[9])}
            if kind == "loop":
                loops.append(record)
            elif kind == "local":
                members.setdefault(submap, []).append(record)
            else:
                raise ValueError(f"{path}: unknown constraint kind {kind!r}")
    for records in members.values():
        records.sort(key=lambda r: r["node"])
    return loops, members, dropped


def closure_error(truth, member, closure):
    gt_m, gt_n = truth.at(member["t"]), truth.at(closure["t"])
    if gt_m is None or gt_n is None:
        return None
    measured = between(member["pose"], closure["pose"])
    true = between(gt_m, gt_n)
    e = between(measured, true)
    return math.hypot(e[0], e[1]), abs(math.degrees(e[2]))


def percentile(values, p):
    if not values:
        return float("nan")
    v = sorted(values)
    return v[int(p * (len(v) - 1))]


def evaluate(constraints_path, truth_path, max_translation_m, max_rotation_deg):
    truth = Truth(truth_path)
    loops, members, dropped = read_constraints(constraints_path)
    rows, missing = [], 0
    for c in loops:
        own = members.get(c["submap"])
        if not own:
            raise ValueError(f"{constraints_path}: submap {c['submap']} has no local constraint")
        anchor = own[0]
        nearest = min(own, key=lambda m: math.hypot(m["pose"][0] - c["pose"][0], m["pose"][1] - c["pose"][1]))
        ea, en = closure_error(truth, anchor, c), closure_error(truth, nearest, c)
        if ea is None or en is None:
            missing += 1
            continue
        rows.append({"submap": c["submap"], "node": c["node"], "t": c["t"], "score": c["score"],
                     "residual_m": c["residual_m"], "residual_deg": c["residual_deg"],
                     "anchor_node": anchor["node"], "anchor_error_m": ea[0], "anchor_error_deg": ea[1],
                     "nearest_node": nearest["node"], "nearest_error_m": en[0], "nearest_error_deg": en[1]})

    def summary(key):
        errors_m = [r[key + "_error_m"] for r in rows]
        errors_deg = [r[key + "_error_deg"] for r in rows]
        ok = [m < max_translation_m and d < max_rotation_deg for m, d in zip(errors_m, errors_deg)]
        good = sum(ok)
        # How the optimised graph treats them: a wrong closure the robust loss overruled keeps a
        # large residual, a right one a small one.
        residual_correct = max((r["residual_m"] for r, k in zip(rows, ok) if k), default=float("nan"))
        residual_wrong = min((r["residual_m"] for r, k in zip(rows, ok) if not k), default=float("nan"))
        return {"correct": good, "residual_m_max_correct": residual_correct, "residual_m_min_wrong": residual_wrong, "precision": good / len(rows) if rows else float("nan"),
                "error_m_median": percentile(errors_m, 0.5), "error_m_max": max(errors_m, default=float("nan")),
                "error_deg_median": percentile(errors_deg, 0.5), "error_deg_max": max(errors_deg, default=float("nan"))}

    return {"constraints": constraints_path, "ground_truth": truth_path,
            "max_translation_m": max_translation_m, "max_rotation_deg": max_rotation_deg,
            "num_loop_closures": len(loops), "num_dropped": dropped, "num_checked": len(rows), "num_without_truth": missing,
            "num_submaps": len(members), "anchor": summary("anchor"), "nearest": summary("nearest"),
            "min_score": min((r["score"] for r in rows), default=float("nan")), "closures": rows}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("constraints")
    parser.add_argument("ground_truth")
    parser.add_argument("--max-translation-m", type=float, default=0.2)
    parser.add_argument("--max-rotation-deg", type=float, default=2.0)
    parser.add_argument("--json", help="write the result (with every closure) here")
    parser.add_argument("--list", action="store_true", help="print every closure outside the thresholds")
    args = parser.parse_args()
    r = evaluate(args.constraints, args.ground_truth, args.max_translation_m, args.max_rotation_deg)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(r, f, indent=1)
    a, n = r["anchor"], r["nearest"]
    print(f"loop closures {r['num_loop_closures']} (dropped by the mapper {r['num_dropped']}, checked {r['num_checked']}, without truth "
          f"{r['num_without_truth']}) in {r['num_submaps']} submaps; thresholds {args.max_translation_m} m, "
          f"{args.max_rotation_deg} deg")
    for name, s in (("anchor", a), ("nearest", n)):
        print(f"  {name:8s} precision {100 * s['precision']:.2f}% ({s['correct']}/{r['num_checked']}); error median "
              f"{s['error_m_median']:.3f} m {s['error_deg_median']:.2f} deg, max {s['error_m_max']:.3f} m "
              f"{s['error_deg_max']:.2f} deg; optimised residual max {s['residual_m_max_correct']:.3f} m (right), "
              f"min {s['residual_m_min_wrong']:.3f} m (wrong)")
    if args.list:
        for c in r["closures"]:
            if not (c["anchor_error_m"] < args.max_translation_m and c["anchor_error_deg"] < args.max_rotation_deg):
                print(f"  submap {c['submap']} node {c['node']} t {c['t']:.2f} score {c['score']:.3f} residual "
                      f"{c['residual_m']:.3f} m {c['residual_deg']:.2f} deg: anchor "
                      f"{c['anchor_error_m']:.3f} m {c['anchor_error_deg']:.2f} deg, nearest (node {c['nearest_node']}) "
                      f"{c['nearest_error_m']:.3f} m {c['nearest_error_deg']:.2f} deg")
    return 0


if __name__ == "__main__":
    sys.exit(main())
