#!/usr/bin/env python3
"""The arrival table of arrival.sh: per speed and goal tolerance, over the given seeds, the
mean and the worst arrival error (GROUND_TRUTH to the goal when the planner reports it
reached), beside the seed paper's deviation. Goals not reached are counted, not averaged.
Usage: arrival_table.py OUT_DIR SEEDS...   (writes OUT_DIR/../arrival.json)"""
import json
import os
import sys

PAPER = {0.1: 0.06, 0.2: 0.09, 0.3: 0.14, 0.4: 0.17, 0.5: 0.17}


def main(out, seeds):
    rows = []
    for name in sorted(os.listdir(out)):
        path = os.path.join(out, name, "arrival.json")
        if not os.path.exists(path):
            continue
        r = json.load(open(path))
        if str(r["seed"]) not in seeds:
            continue
        for g in r["goals"]:
            rows.append(dict(g, seed=r["seed"], speed_mps=r["speed_mps"]))
    cells = {}
    for g in rows:
        cells.setdefault((g["speed_mps"], g["tolerance_m"]), []).append(g)
    print(f"seeds {' '.join(seeds)}; tolerance 0 = the planner's default (0.15 m)")
    print("| speed (m/s) | tolerance (m) | paper (m) | arrival mean (m) | arrival max (m) | at rest mean (m) | SLAM error mean (m) | reached |")
    print("|---|---|---|---|---|---|---|---|")
    table = []
    for (speed, tol), gs in sorted(cells.items()):
        ok = [g for g in gs if g.get("outcome") == "reached"]
        mean = lambda k: sum(g[k] for g in ok) / len(ok) if ok else float("nan")
        cell = {"speed_mps": speed, "tolerance_m": tol, "paper_m": PAPER.get(speed), "n": len(gs), "reached": len(ok),
                "arrival_mean_m": mean("arrival_error_m"), "arrival_max_m": max((g["arrival_error_m"] for g in ok), default=float("nan")),
                "rest_mean_m": mean("rest_error_m"), "slam_error_mean_m": mean("slam_error_m")}
        table.append(cell)
        print(f"| {speed} | {tol if tol > 0 else 'default'} | {PAPER.get(speed, float('nan')):.2f} | {cell['arrival_mean_m']:.3f} | "
              f"{cell['arrival_max_m']:.3f} | {cell['rest_mean_m']:.3f} | {cell['slam_error_mean_m']:.3f} | {len(ok)}/{len(gs)} |")
    path = os.path.join(os.path.dirname(os.path.abspath(out)), "arrival.json")
    json.dump({"seeds": [int(s) for s in seeds], "table": table, "goals": rows}, open(path, "w"), indent=1)
    print(f"json: {path}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2:])
