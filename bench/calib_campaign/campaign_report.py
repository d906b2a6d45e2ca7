"""The campaign's table (Markdown), JSON and plot (SVG) from the scored logs of each half."""

import json
import math
import os

import scoring


def fmt(v, spec="%.2f"):
    return "–" if v is None or (isinstance(v, float) and math.isnan(v)) else spec % v


def pct(v):
    return "–" if v is None else "%.0f %%" % (100 * v)


def slip_probes(results, work):
    """seed -> {"slip_ratio": stddev} from the probe runs (the slip refitted in the true box)."""
    out = {}
    for r in results:
        path = os.path.join(work, "logs", str(r["case"]["seed"]), "probe_slip.json")
        if not os.path.exists(path):
            continue
        probe = json.load(open(path))
        for e in probe.get("apply", {}).get("refitted_here", []):
            sd = e["model_stddev"].get("slip_ratio")
            if e["name"] == "region_slip" and sd:
                out[r["case"]["seed"]] = {"slip_ratio": sd}
    return out


def slip_noise(results, work):
    """The probe's fitted slip on clean logs, in its own standard deviations (a check that
    the slip's stddev is honest)."""
    z = []
    for r in results:
        if r["case"]["truth"]:
            continue
        path = os.path.join(work, "logs", str(r["case"]["seed"]), "probe_slip.json")
        if not os.path.exists(path):
            continue
        for e in json.load(open(path)).get("apply", {}).get("refitted_here", []):
            sd = e["model_stddev"].get("slip_ratio")
            if e["name"] == "region_slip" and sd:
                z.append(e["model_parameters"]["slip_ratio"] / sd)
    return z


def effect_table(summaries):
    lines = ["| effect | half | injected | named | recall | at >= 3x detectability | named | recall | false "
             "discoveries | precision |", "|---|---|---|---|---|---|---|---|---|---|"]
    for effect in scoring.ORDER:
        for half, summary in summaries.items():
            p = summary["per_effect"][effect]
            lines.append("| %s | %s | %d | %d | %s | %d | %d | %s | %d | %s |" % (
                effect, half, p["injected"], p["named"], pct(p["recall"]), p["injected_3x"], p["named_3x"],
                pct(p["recall_3x"]), p["false"], pct(p["precision"])))
    return "\n".join(lines)


def pooled_table(summaries):
    lines = ["| half | logs | clean logs | clean logs with a false discovery | false discoveries (all logs) | effects "
             ">= 3x | recall >= 3x | parameters scored | within 3 sigma | held-out heading RMSE, median before -> "
             "after (deg) | held-out translation RMSE, median before -> after (m) | 'none' reported where the true "
             "model halves an error |", "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for half, s in summaries.items():
        lines.append("| %s | %d | %d | %d | %d | %d | %s | %d | %s | %s -> %s | %s -> %s | %s |" % (
            half, s["logs"], s["clean_logs"], s["clean_logs_with_a_false_discovery"], s["false_discoveries"],
            s["effects_3x"], pct(s["recall_3x"]), s["parameters_scored"], pct(s["parameters_within_3_sigma"]),
            fmt(s["heading_before_median"], "%.3f"), fmt(s["heading_after_median"], "%.3f"),
            fmt(s["translation_before_median"], "%.4f"), fmt(s["translation_after_median"], "%.4f"),
            s.get("none_but_halvable", "–")))
    return "\n".join(lines)


def log_table(rows):
    lines = ["| seed | rig | world | route | injected (size in detectability units) | named | dropped | held-out heading "
             "before -> after (deg) | translation before -> after (m) |", "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        injected = ", ".join("%s %s" % (e["effect"], fmt(e["magnitude_det"], "%.1f")) for e in r["effects"]) or "none"
        named = "run failed" if r["named"] is None else (", ".join(r["named"]) or "none")
        b, a = r.get("before", {}), r.get("after", {})
        lines.append("| %d | %s | %s | %s | %s | %s | %s | %s -> %s | %s -> %s |" % (
            r["seed"], r["rig"], r["world"], r["route"], injected, named, ", ".join(r.get("dropped", [])),
            fmt(b.get("odometry_heading_rmse_deg"), "%.3f"), fmt(a.get("odometry_heading_rmse_deg"), "%.3f"),
            fmt(b.get("odometry_translation_rmse_m"), "%.4f"), fmt(a.get("odometry_translation_rmse_m"), "%.4f")))
    return "\n".join(lines)


def svg(rows_by_half, path):
    """Per half: every injected effect at its size in detectability units (log scale),
    filled when cairn-calibrate named it; the 3x line dashed; false discoveries as crosses."""
    effects = scoring.ORDER
    width, row_h, left, top = 460, 22, 130, 40
    height = top + row_h * len(effects) + 50
    out = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" font-size="11">'
           % (width * len(rows_by_half) + 20, height)]
    lo, hi = -1.0, 3.0  # log10 of the size in detectability units

    def x_of(m, ox):
        v = min(max(math.log10(max(m, 1e-3)), lo), hi)
        return ox + left + (v - lo) / (hi - lo) * (width - left - 20)

    for panel, (half, rows) in enumerate(rows_by_half.items()):
        ox = panel * width + 10
        out.append('<text x="%d" y="18" font-size="13">%s half: named (filled) or missed (open); x false '
                   'discovery</text>' % (ox + 10, half))
        for i, effect in enumerate(effects):
            y = top + i * row_h + row_h / 2
            out.append('<text x="%d" y="%.0f" text-anchor="end">%s</text>' % (ox + left - 6, y + 4, effect))
            out.append('<line x1="%d" y1="%.0f" x2="%d" y2="%.0f" stroke="#ddd"/>' % (ox + left, y, ox + width - 20, y))
        for tick in range(int(lo), int(hi) + 1):
            x = x_of(10 ** tick, ox)
            out.append('<line x1="%.1f" y1="%d" x2="%.1f" y2="%d" stroke="#eee"/>' % (x, top, x, top + row_h * len(effects)))
            out.append('<text x="%.1f" y="%d" text-anchor="middle">%g</text>' % (x, top + row_h * len(effects) + 14, 10 ** tick))
        x3 = x_of(3.0, ox)
        out.append('<line x1="%.1f" y1="%d" x2="%.1f" y2="%d" stroke="#888" stroke-dasharray="4,3"/>' % (
            x3, top - 4, x3, top + row_h * len(effects)))
        out.append('<text x="%d" y="%d" text-anchor="middle">size / detectability (3x dashed; unknown at the '
                   'left)</text>' % (ox + left + (width - left) / 2, top + row_h * len(effects) + 30))
        for r in rows:
            for e in r["effects"]:
                y = top + effects.index(e["effect"]) * row_h + row_h / 2 + ((r["seed"] * 7) % 9 - 4)
                x = x_of(e["magnitude_det"], ox) if e["magnitude_det"] else ox + left - 2
                fill = "#1f77b4" if e["named"] else "none"
                out.append('<circle cx="%.1f" cy="%.1f" r="3.5" fill="%s" stroke="#1f77b4"><title>seed %d</title>'
                           '</circle>' % (x, y, fill, r["seed"]))
            for effect in r["false_discoveries"]:
                y = top + effects.index(effect) * row_h + row_h / 2
                x = ox + width - 30 - (r["seed"] % 10) * 4
                out.append('<text x="%.1f" y="%.1f" fill="#d62728" text-anchor="middle">x<title>seed %d</title></text>'
                           % (x, y + 4, r["seed"]))
    out.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def transfer_table(transfers):
    lines = ["| half | pair | rig | world | true effects | patch from the first log | second log: heading RMSE "
             "declared -> patched (deg) | translation RMSE (m) | wheels against ground truth: heading (deg) | "
             "translation (m) |", "|---|---|---|---|---|---|---|---|---|---|"]
    for half, items in transfers.items():
        for t in items:
            if "apply" not in t:
                lines.append("| %s | %d -> %d | | | | run failed | | | | |" % (half, t["pair"][0], t["pair"][1]))
                continue
            a = t["apply"]["against_patched_slam"]
            g = t["apply"].get("odometry_against_ground_truth") or {}
            b, f = a["before"]["all"], a["after"]["all"]
            gb, gf = (g.get("declared") or {}).get("all", {}), (g.get("patched") or {}).get("all", {})
            lines.append("| %s | %d -> %d | %s | %s | %s | %s | %s -> %s | %s -> %s | %s -> %s | %s -> %s |" % (
                half, t["pair"][0], t["pair"][1], t["case"]["rig"], t["case"]["world"],
                ", ".join(sorted(t["case"]["truth"])), ", ".join(t["patch_effects"]) or "none",
                fmt(b["odometry_heading_rmse_deg"], "%.3f"), fmt(f["odometry_heading_rmse_deg"], "%.3f"),
                fmt(b["odometry_translation_rmse_m"], "%.4f"), fmt(f["odometry_translation_rmse_m"], "%.4f"),
                fmt(gb.get("odometry_heading_rmse_deg"), "%.3f"), fmt(gf.get("odometry_heading_rmse_deg"), "%.3f"),
                fmt(gb.get("odometry_translation_rmse_m"), "%.4f"), fmt(gf.get("odometry_translation_rmse_m"), "%.4f")))
    return "\n".join(lines)
