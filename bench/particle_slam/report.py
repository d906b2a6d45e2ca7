#!/usr/bin/env python3
"""Table, JSON and SVG plot of the particle-filter study from every cell run so far.

    python3 bench/particle_slam/report.py BUILD/bench/particle_slam

Reads cells/<dataset>-p<particles>-s<minimum_score>[-seed<k>]/{stats.json,eval.json,time.txt};
writes study.md, study.json and study.svg next to them and prints the table. The grid table
and the plot are seed 1's cells; a second table lists every setting run with more seeds.
"""
import glob
import json
import os
import re
import subprocess
import sys

DATASETS = ["intel", "fr079", "mit-csail"]
LABELS = {"intel": "Intel", "fr079": "Freiburg 079", "mit-csail": "MIT CSAIL"}
# Kuemmerle et al. 2009, RBPF (GMapping) with 50 particles, via the data README (CAIRN_DATA_DIR) §6.
GMAPPING = {"intel": (0.070, 0.083), "fr079": (0.061, 0.044), "mit-csail": (0.049, 0.049)}
GRID_PARTICLES = [30, 50, 70, 90, 120]
GRID_SCORES = [0, 25, 50]
COLORS = {0: "#1b9e77", 25: "#d95f02", 50: "#7570b3"}


def time_v(path):
    text = open(path).read()
    wall = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (\S+)", text).group(1)
    seconds = 0.0
    for part in wall.split(":"):
        seconds = seconds * 60 + float(part)
    rss_kb = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", text).group(1))
    cpu = float(re.search(r"User time \(seconds\): ([0-9.]+)", text).group(1)) + float(
        re.search(r"System time \(seconds\): ([0-9.]+)", text).group(1))
    return seconds, rss_kb / 1024.0, cpu


def load_cells(out):
    cells = []
    for cell_dir in sorted(glob.glob(os.path.join(out, "cells", "*"))):
        m = re.match(r"(.+)-p(\d+)-s([0-9.]+?)(?:-seed(\d+))?$", os.path.basename(cell_dir))
        if not m or not os.path.exists(os.path.join(cell_dir, "eval.json")):
            continue
        try:
            ev = json.load(open(os.path.join(cell_dir, "eval.json")))
            st = json.load(open(os.path.join(cell_dir, "stats.json")))
            wall, rss, cpu = time_v(os.path.join(cell_dir, "time.txt"))
        except (ValueError, AttributeError, OSError):
            continue
        score = float(m.group(3))
        cells.append({
            "dataset": m.group(1), "particles": int(m.group(2)), "minimum_score": int(score) if score.is_integer() else score,
            "seed": int(m.group(4)) if m.group(4) else 1,
            "relations_used": ev["used"], "relations_missing": ev["missing"],
            "translation_m": ev["translation_m"], "rotation_deg": ev["rotation_deg"],
            "translation_sq_m2": ev.get("translation_sq_m2"), "rotation_sq_deg2": ev.get("rotation_sq_deg2"),
            "wall_s": wall, "cpu_s": cpu, "peak_rss_mb": rss, "log_s": st["log_seconds"],
            "real_time_factor": st["log_seconds"] / cpu if cpu > 0 else None,
            "steps": st["steps"], "resamples": st["resamples"], "neff_mean": st["neff_mean"], "neff_min": st["neff_min"],
            "fallback_fraction": st["fallback_draws"] / max(1, st["fallback_draws"] + st["proposal_draws"]),
            "ms_per_step": st["ms_per_step"], "map_tiles_mb": st["map_tiles_mb"],
            "reversed_odometry": st.get("reversed_odometry"),
            "run_at": os.path.getmtime(os.path.join(cell_dir, "eval.json")),
            # Cells run before run.sh recorded the commit (at or before 8711345, base_link poses).
            "commit": (open(os.path.join(cell_dir, "commit.txt")).read().strip()
                       if os.path.exists(os.path.join(cell_dir, "commit.txt")) else "old"),
        })
    order = {d: i for i, d in enumerate(DATASETS)}
    cells.sort(key=lambda c: (order.get(c["dataset"], 99), c["particles"], c["minimum_score"], c["seed"]))
    return cells


def markdown(cells):
    lines = ["| dataset | particles | min. score | transl. error (m) | rot. (deg) | wall (s) | CPU (s) | x real time (CPU) "
             "| peak RSS (MB) | steps | resamples | mean N_eff | fallback | reversed odom. (scans) | commit |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for c in cells:
        t, r = c["translation_m"], c["rotation_deg"]
        lines.append(f"| {LABELS.get(c['dataset'], c['dataset'])} | {c['particles']} | {c['minimum_score']} "
                     f"| {t['mean']:.3f} ± {t['std']:.3f} | {r['mean']:.2f} | {c['wall_s']:.0f} | {c['cpu_s']:.0f} "
                     f"| {c['real_time_factor']:.1f} | {c['peak_rss_mb']:.0f} | {c['steps']} | {c['resamples']} "
                     f"| {c['neff_mean']:.1f} | {100 * c['fallback_fraction']:.0f} % "
                     f"| {'' if c['reversed_odometry'] is None else c['reversed_odometry']} | {c['commit']} |")
    for d in DATASETS:
        lines.append(f"| {LABELS[d]} | GMapping, 50 [K09] | | {GMAPPING[d][0]:.3f} ± {GMAPPING[d][1]:.3f} | | | | | | | | | | | |")
    if any(c["commit"] == "old" for c in cells):
        lines.append("")
        lines.append("commit `old`: run before run.sh recorded the commit (the filter at or before 8711345, base_link "
                     "poses scored: Freiburg 079's are 4 cm behind the lidar the relations are of); not comparable with "
                     "the cells run at a commit.")
    done = {(c["dataset"], c["particles"], c["minimum_score"]) for c in cells}
    missing = [f"{LABELS[d]} {n}/{s}" for d in DATASETS for n in GRID_PARTICLES for s in GRID_SCORES if (d, n, s) not in done]
    if missing:
        lines.append("")
        lines.append(f"Not run ({len(missing)} of {len(DATASETS) * len(GRID_PARTICLES) * len(GRID_SCORES)} cells, "
                     f"particles/minimum_score): " + ", ".join(missing) + ".")
    return "\n".join(lines) + "\n"


def seed_table(all_cells):
    """Settings run with more than one seed: the error per seed and the mean over seeds."""
    groups = {}
    for c in all_cells:
        groups.setdefault((c["dataset"], c["particles"], c["minimum_score"]), []).append(c)
    rows = [(k, v) for k, v in groups.items() if len(v) > 1]
    if not rows:
        return ""
    seeds = sorted({c["seed"] for _, v in rows for c in v})
    lines = ["", "Seeds (`rbpf.filter.seed`; seed 1 is the cell above): translation error (m), mean ± std per run", "",
             "| dataset | particles / min. score | " + " | ".join(f"seed {k}" for k in seeds) + " | mean over seeds | commits |",
             "|---|---|" + "---|" * len(seeds) + "---|---|"]
    for (d, n, sc), v in rows:
        by_seed = {c["seed"]: c for c in v}
        cols = [f"{by_seed[k]['translation_m']['mean']:.3f} ± {by_seed[k]['translation_m']['std']:.3f}" if k in by_seed else ""
                for k in seeds]
        mean = sum(c["translation_m"]["mean"] for c in v) / len(v)
        commits = ", ".join(sorted({c["commit"] for c in v}))
        lines.append(f"| {LABELS.get(d, d)} | {n} / {sc} | " + " | ".join(cols) + f" | {mean:.3f} | {commits} |")
    return "\n".join(lines) + "\n"


# rbpf_{intel,fr079,mit-csail}.yaml (each log's mount, now taken from TF_STATIC) are gone; they stay listed
# so that cells run at commits that had them compare by them too.
FILTER_PATHS = ["libs/particle_slam", "bench/particle_slam/bench_rbpf.cpp", "configs/mapper/rbpf.yaml",
                "configs/mapper/rbpf_intel.yaml", "configs/mapper/rbpf_fr079.yaml", "configs/mapper/rbpf_mit-csail.yaml"]


def same_filter(a, b):
    """Whether cells run at commits a and b ran the same particle filter (its sources and configs)."""
    if a == b:
        return True
    if a in ("old", "") or b in ("old", "") or a.endswith("+") or b.endswith("+"):
        return False
    try:
        return subprocess.run(["git", "diff", "--quiet", a, b, "--"] + FILTER_PATHS,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode == 0
    except OSError:
        return False


def svg(cells, current):
    """Two rows of panels: translation error and CPU time against particles, one column per dataset.
    Cells that ran the newest cell's filter (same particle-filter sources and configs) are joined by lines;
    older ones are hollow circles."""
    pw, ph, ml, mt, gap = 260, 180, 60, 40, 70
    width = ml + len(DATASETS) * (pw + gap)
    height = mt + 2 * (ph + gap) + 20
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" font-family="sans-serif" font-size="11">',
           f'<rect width="{width}" height="{height}" fill="white"/>']
    xs = [30, 50, 70, 90, 120]

    def px(i, n):
        return ml + i * (pw + gap) + (n - 20) / (130 - 20) * pw

    for row, (key, title) in enumerate([("err", "relation translation error (m), mean"), ("cpu", "CPU time (s)")]):
        y0 = mt + row * (ph + gap)
        for i, d in enumerate(DATASETS):
            mine = [c for c in cells if c["dataset"] == d]
            vals = [c["translation_m"]["mean"] if key == "err" else c["cpu_s"] for c in mine]
            if key == "err":
                vals.append(GMAPPING[d][0])
            vmax = max(vals) * 1.15 if vals else 1.0

            def py(v):
                return y0 + ph - v / vmax * ph

            x0 = ml + i * (pw + gap)
            out.append(f'<rect x="{x0}" y="{y0}" width="{pw}" height="{ph}" fill="none" stroke="#444"/>')
            out.append(f'<text x="{x0 + pw / 2}" y="{y0 - 8}" text-anchor="middle">{LABELS[d]}: {title}</text>')
            for k in range(5):
                v = vmax * k / 4
                out.append(f'<line x1="{x0 - 4}" y1="{py(v):.1f}" x2="{x0}" y2="{py(v):.1f}" stroke="#444"/>')
                out.append(f'<text x="{x0 - 6}" y="{py(v) + 4:.1f}" text-anchor="end">{v:.3g}</text>')
            for n in xs:
                out.append(f'<text x="{px(i, n):.1f}" y="{y0 + ph + 14}" text-anchor="middle">{n}</text>')
            out.append(f'<text x="{x0 + pw / 2}" y="{y0 + ph + 28}" text-anchor="middle">particles</text>')
            if key == "err":
                g = py(GMAPPING[d][0])
                out.append(f'<line x1="{x0}" y1="{g:.1f}" x2="{x0 + pw}" y2="{g:.1f}" stroke="#999" stroke-dasharray="4,3"/>')
                out.append(f'<text x="{x0 + pw - 4}" y="{g - 4:.1f}" text-anchor="end" fill="#777">GMapping 50 [K09]</text>')
            for s, color in COLORS.items():
                pts = sorted((c["particles"], c["translation_m"]["mean"] if key == "err" else c["cpu_s"],
                              c["current"]) for c in mine if c["minimum_score"] == s)
                if not pts:
                    continue
                now = [(n, v) for n, v, is_current in pts if is_current]
                if len(now) > 1:
                    path = " ".join(f"{px(i, n):.1f},{py(v):.1f}" for n, v in now)
                    out.append(f'<polyline points="{path}" fill="none" stroke="{color}" stroke-width="1.5"/>')
                for n, v, is_current in pts:
                    fill = color if is_current else "white"
                    out.append(f'<circle cx="{px(i, n):.1f}" cy="{py(v):.1f}" r="3" fill="{fill}" stroke="{color}"/>')
    for k, (s, color) in enumerate(COLORS.items()):
        out.append(f'<circle cx="{ml + k * 130}" cy="{height - 12}" r="4" fill="{color}"/>')
        out.append(f'<text x="{ml + k * 130 + 8}" y="{height - 8}">minimum_score {s}</text>')
    out.append(f'<text x="{ml + len(COLORS) * 130}" y="{height - 8}">filled: the filter of commit {current}; hollow: older filters</text>')
    out.append("</svg>")
    return "\n".join(out) + "\n"


def main():
    out = sys.argv[1]
    all_cells = load_cells(out)
    current = max(all_cells, key=lambda c: c["run_at"])["commit"] if all_cells else ""
    for c in all_cells:
        c["current"] = same_filter(c["commit"], current)
    cells = [c for c in all_cells if c["seed"] == 1]
    table = markdown(cells) + seed_table(all_cells)
    open(os.path.join(out, "study.md"), "w").write(table)
    json.dump({"method": "cairn-bench-rbpf offline over the imported benchmark bag; best particle's pose at every scan; "
                         "cairn-eval relations (nearest stamp within 0.001 s, population std); wall time, CPU time and "
                         "peak RSS from /usr/bin/time -v; x real time = log duration / CPU time",
               "reference": {d: {"translation_mean_m": m, "translation_std_m": s, "source": "K09 via the data README"}
                             for d, (m, s) in GMAPPING.items()},
               "cells": all_cells}, open(os.path.join(out, "study.json"), "w"), indent=2)
    open(os.path.join(out, "study.svg"), "w").write(svg(cells, current))
    print(table)
    print(f"wrote {out}/study.md, study.json, study.svg ({len(all_cells)} cells, {len(cells)} at seed 1)")


if __name__ == "__main__":
    main()
