#!/usr/bin/env python3
"""Per seed, run.sh's original and improved pipelines side by side, judged as the README
says: the worst maximum offset over the five speeds and the mean ATE rmse over them; and
per seed and speed, how often the improved pipeline is below the original.
Usage: summary.py SEED002_JSON... (run.sh's seed002.json files)   Markdown on stdout."""
import json
import sys


def main(paths):
    rows = [r for p in paths for r in json.load(open(p))]
    by = {}
    for r in rows:
        by.setdefault(r["seed"], {}).setdefault(r["pipeline"], {})[r["speed_mps"]] = r
    print("| seed | worst max offset (m): original | improved | mean ATE rmse (m): original | improved | improved below on both | "
          "speeds with improved max below | speeds with improved rmse below |")
    print("|---|---|---|---|---|---|---|---|")
    totals = [0, 0, 0, 0]
    for seed in sorted(by):
        o, i = by[seed]["original"], by[seed]["improved"]
        speeds = sorted(set(o) & set(i))
        wo, wi = max(o[s]["max_m"] for s in speeds), max(i[s]["max_m"] for s in speeds)
        ro, ri = (sum(d[s]["rmse_m"] for s in speeds) / len(speeds) for d in (o, i))
        nmax = sum(i[s]["max_m"] < o[s]["max_m"] for s in speeds)
        nrmse = sum(i[s]["rmse_m"] < o[s]["rmse_m"] for s in speeds)
        both = wi < wo and ri < ro
        totals = [totals[0] + both, totals[1] + 1, totals[2] + nmax, totals[3] + nrmse]
        print(f"| {seed} | {wo:.3f} | {wi:.3f} | {ro:.4f} | {ri:.4f} | {'yes' if both else 'no'} | {nmax}/{len(speeds)} | "
              f"{nrmse}/{len(speeds)} |")
    print(f"\nimproved below the original on both: {totals[0]} of {totals[1]} seeds; max offset below in {totals[2]}, "
          f"rmse below in {totals[3]} of {5 * totals[1]} seed-speed runs")


if __name__ == "__main__":
    main(sys.argv[1:])
