"""Scores the campaign's cairn-calibrate reports against the generator's truth: per effect
recall and precision, recall of the effects at or above 3x their measured detectability,
parameter errors in units of the reported standard deviation, false discoveries on clean
logs, and held-out errors before and after.

Detectability of a model parameter (per rig): z_accept times its noise floor, the RMS of
the value cairn-calibrate fits for it on the tuning half's clean logs when it is forced in
(the first selection round of the first pass scores every candidate against the declared
model, effect or not: report.json iterations[0].selection[*].candidates[*].fit; a slip
region's from the probe runs, per log, in the log's own box). z_accept is the z-score at
which the selection accepts the effect (z_accept() below). An effect's magnitude in
detectability units is the largest of its parameters' |value - identity| / detectability;
"at or above 3x" means that magnitude >= 3.
"""

import math

IDENTITY = {
    "wheel_radii": {"scale_left": 1.0, "scale_right": 1.0},
    "track_width": {"scale": 1.0},
    "lidar_mount": {"offset_x_m": 0.0, "offset_y_m": 0.0, "offset_yaw_rad": 0.0},
    "lidar_time_offset": {"offset_s": 0.0},
    "lidar_sweep": {"sweep_s": 0.0},
    "region_slip": {"slip_ratio": 0.0},
    "range_scale": {"scale": 1.0},
    "range_bias": {"bias_m": 0.0},
    "gyro_bias_scale": {"bias_radps": 0.0, "scale": 1.0},
}
ORDER = list(IDENTITY)
# The selection accepts an odometry effect of k parameters when BIC falls by more than
# BIC_MARGIN with k ln(n) per parameter (n residual components of the fitting windows):
# for an effect in one of its parameters, at z = sqrt(BIC_MARGIN + k ln n) standard
# deviations. Scan-only effects at SCAN_FIT_MIN_Z (configs/calib/calibrate.yaml).
BIC_MARGIN = 10.0
SCAN_FIT_MIN_Z = 4.0
SCAN_ONLY = {"range_bias", "lidar_sweep"}
Z_ACCEPT = 3.8  # the one-parameter value on 35 fitting windows, for tables


def z_accept(effect, fit_windows):
    if effect in SCAN_ONLY:
        return SCAN_FIT_MIN_Z
    k = 5 if effect == "region_slip" else len(IDENTITY[effect])  # a slip region's box is chosen too
    return math.sqrt(BIC_MARGIN + k * math.log(max(3 * fit_windows, 2)))


def rms(values):
    return math.sqrt(sum(v * v for v in values) / len(values)) if values else float("nan")


def median(values):
    v = sorted(values)
    if not v:
        return float("nan")
    return v[len(v) // 2] if len(v) % 2 else 0.5 * (v[len(v) // 2 - 1] + v[len(v) // 2])


def first_round_fits(report):
    """{effect: {parameter: value}} of every candidate scored against the declared model."""
    out = {}
    iterations = report.get("iterations", [])
    if not iterations:
        return out
    for round_ in iterations[0].get("selection", []):
        if round_.get("model"):
            continue
        for c in round_.get("candidates", []):
            fit = c.get("fit", {}).get("model_parameters", {})
            if fit:
                out[c["effect"]] = fit
    return out


def noise_floors(results):
    """(rig, effect, parameter) -> RMS of the fitted deviation from identity on clean logs."""
    samples = {}
    for r in results:
        if r["case"]["truth"] or "report" not in r:
            continue
        for effect, fit in first_round_fits(r["report"]).items():
            for parameter, value in fit.items():
                identity = IDENTITY.get(effect, {}).get(parameter)
                if identity is None or value is None:
                    continue
                samples.setdefault((r["case"]["rig"], effect, parameter), []).append(value - identity)
    return {k: rms(v) for k, v in samples.items() if len(v) >= 2}


def detectability(floors, rig, effect, parameter, fit_windows, probe=None):
    floor = probe if probe is not None else floors.get((rig, effect, parameter))
    return None if floor is None else z_accept(effect, fit_windows) * floor


def magnitude(truth_params, effect, rig, floors, fit_windows, probes=None):
    """The effect's size in detectability units (None when no detectability is known)."""
    best = None
    for parameter, value in truth_params.items():
        probe = (probes or {}).get(parameter)
        d = detectability(floors, rig, effect, parameter, fit_windows, probe)
        if not d:
            continue
        m = abs(value - IDENTITY[effect][parameter]) / d
        best = m if best is None else max(best, m)
    return best


def gauge_truth(truth, named):
    """With wheel radii, track width and range scale all in the model, the estimator fixes
    the mean wheel scale at 1 (the three share one degree of freedom against SLAM): the
    truth in that gauge."""
    if not {"wheel_radii", "track_width", "range_scale"} <= set(named):
        return truth
    t = {k: dict(v) for k, v in truth.items()}
    w = t.get("wheel_radii", {"scale_left": 1.0, "scale_right": 1.0})
    c = 0.5 * (w["scale_left"] + w["scale_right"])
    t["wheel_radii"] = {"scale_left": w["scale_left"] / c, "scale_right": w["scale_right"] / c}
    t["track_width"] = {"scale": t.get("track_width", {"scale": 1.0})["scale"] / c}
    t["range_scale"] = {"scale": t.get("range_scale", {"scale": 1.0})["scale"] * c}
    return t


def box_iou(a, b):
    ix = max(0.0, min(a[2], b[2]) - max(a[0], b[0]))
    iy = max(0.0, min(a[3], b[3]) - max(a[1], b[1]))
    inter = ix * iy
    union = (a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - inter
    return inter / union if union > 0 else 0.0


def score_log(result, floors, slip_probes):
    case = result["case"]
    row = {"seed": case["seed"], "rig": case["rig"], "world": case["world"], "route": case["route"],
           "injected": sorted(case["truth"]), "named": [], "exit_code": result["exit_code"], "effects": [],
           "false_discoveries": [], "parameters": []}
    if "report" not in result:
        row["named"] = None
        return row
    report = result["report"]
    named = {e["name"]: e for e in report["effects"]}
    row["named"] = sorted(named)
    row["before"], row["after"] = report["before"], report["after"]
    row["dropped"] = [d["name"] for d in report.get("dropped_effects", [])]
    truth = gauge_truth(case["truth"], named)
    for effect in sorted(set(case["truth"]) | set(named)):
        if effect not in case["truth"]:
            row["false_discoveries"].append(effect)
            continue
        probes = slip_probes.get(case["seed"]) if effect == "region_slip" else None
        m = magnitude(case["truth"][effect], effect, case["rig"], floors, report["heldout"]["fit_windows"], probes)
        entry = {"effect": effect, "named": effect in named, "magnitude_det": m, "truth": case["truth"][effect]}
        if effect in named:
            e = named[effect]
            for parameter, true_value in truth[effect].items():
                value = e["model_parameters"].get(parameter)
                sd = e["model_stddev"].get(parameter)
                z = (value - true_value) / sd if value is not None and sd else None
                row["parameters"].append({"effect": effect, "parameter": parameter, "true": true_value,
                                          "estimate": value, "stddev": sd, "z": z})
            if effect == "region_slip" and case.get("slip_box_map"):
                p = e["parameters"]
                box = [p["box_x_min_m"], p["box_y_min_m"], p["box_x_max_m"], p["box_y_max_m"]]
                entry["box_iou"] = box_iou(box, case["slip_box_map"])
        row["effects"].append(entry)
    return row


def summarize(rows):
    """Per effect recall (all, and at >= 3x detectability) and precision; pooled figures."""
    per = {e: {"injected": 0, "named": 0, "injected_3x": 0, "named_3x": 0, "false": 0, "unknown_det": 0}
           for e in ORDER}
    z_all, clean, clean_false, none_reported = [], 0, 0, []
    for row in rows:
        if row["named"] is None:
            continue
        if not row["injected"]:
            clean += 1
            clean_false += 1 if row["named"] else 0
        for entry in row["effects"]:
            p = per[entry["effect"]]
            p["injected"] += 1
            p["named"] += entry["named"]
            if entry["magnitude_det"] is None:
                p["unknown_det"] += 1
            elif entry["magnitude_det"] >= 3.0:
                p["injected_3x"] += 1
                p["named_3x"] += entry["named"]
        for effect in row["false_discoveries"]:
            per[effect]["false"] += 1
        for p in row["parameters"]:
            if p["z"] is not None:
                z_all.append(p)
    for p in per.values():
        p["recall"] = p["named"] / p["injected"] if p["injected"] else None
        p["recall_3x"] = p["named_3x"] / p["injected_3x"] if p["injected_3x"] else None
        named_total = p["named"] + p["false"]
        p["precision"] = p["named"] / named_total if named_total else None
    injected_3x = sum(p["injected_3x"] for p in per.values())
    named_3x = sum(p["named_3x"] for p in per.values())
    within = sum(1 for p in z_all if abs(p["z"]) <= 3.0)
    return {
        "per_effect": per,
        "logs": sum(1 for r in rows if r["named"] is not None),
        "failed_runs": sum(1 for r in rows if r["named"] is None),
        "clean_logs": clean,
        "clean_logs_with_a_false_discovery": clean_false,
        "false_discoveries": sum(p["false"] for p in per.values()),
        "recall_3x": named_3x / injected_3x if injected_3x else None,
        "effects_3x": injected_3x,
        "parameters_scored": len(z_all),
        "parameters_within_3_sigma": within / len(z_all) if z_all else None,
    }
