#!/usr/bin/env python3
"""The mapper's memory over a long, repetitive log: RSS at the warm-up mark vs at the end.

  python3 bench/mapper_memory/run.py [--build build] [--duration 1800] [--warmup 180]
      [--config NAME=MAPPER_CONFIG ...]

cairn-sim writes --duration seconds of the soak's world driving its route over and over
(sim_long.yaml, seed 1: the same log every time, kept in BUILD/bench/mapper_memory/ and made
again when cairn-sim is newer). Each mapper config then maps it offline (the live handlers);
while it runs, its VmRSS is read from /proc every 0.25 s of wall time and tied to the log time
of the runtime's progress line (printed every 3 s of wall time to a terminal: stderr is a pty
here). A sample's log time is interpolated in wall time between the two progress lines around it.
RSS at warm-up is the last sample at or before --warmup s of log time, RSS at the end the
last sample before the last progress line (the end of the log, before the final
optimisation), and the peak is the kernel's (wait4's ru_maxrss, final optimisation included). ATE against GROUND_TRUTH by cairn-eval. The default configs:
configs/mapper/sim.yaml as deployed (trimmer on) and trimmer_off.yaml (the same, trimmer
off), both in the same run, so the ratio compares like with like on one machine state.
Table on stdout, JSON in BUILD/bench/mapper_memory.json.
"""

import argparse
import json
import os
import pty
import re
import select
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_CONFIGS = [("trimmer off", "bench/mapper_memory/trimmer_off.yaml"), ("sim.yaml (trimmer on)", "configs/mapper/sim.yaml")]
PROGRESS = re.compile(r"mapper: ([\d.]+) / ([\d.]+) s of log")


def run(cmd):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0:
        sys.exit(f"{' '.join(cmd)}: exit {r.returncode}\n{r.stdout[-3000:]}")
    return r.stdout


def rss_mb(pid):
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        return None
    return None


def mapped(cmd):
    """Runs the mapper with stderr on a pty; returns (samples [(log_s, rss_mb)], output text, peak MB, CPU s)."""
    # pylint: disable=too-many-locals
    master, slave = pty.openpty()
    start = time.monotonic()
    proc = subprocess.Popen(cmd, stdout=slave, stderr=slave, stdin=subprocess.DEVNULL)
    os.close(slave)
    samples, text, progress, buffer = [], [], [(0.0, 0.0)], b""
    status = rusage = None
    while status is None:
        ready, _, _ = select.select([master], [], [], 0.25)
        if ready:
            try:
                chunk = os.read(master, 65536)
            except OSError:
                chunk = b""
            buffer += chunk
            *lines, buffer = buffer.split(b"\n")
            for line in lines:
                decoded = line.decode(errors="replace").rstrip("\r")
                text.append(decoded)
                m = PROGRESS.search(decoded)
                if m:
                    progress.append((time.monotonic() - start, float(m.group(1))))
        rss = rss_mb(proc.pid)
        if rss is not None:
            samples.append((time.monotonic() - start, rss))
        pid, st, ru = os.wait4(proc.pid, os.WNOHANG)
        if pid != 0:
            status, rusage = st, ru
    try:
        while True:
            chunk = os.read(master, 65536)
            if not chunk:
                break
            buffer += chunk
    except OSError:
        pass
    os.close(master)
    text += [line.decode(errors="replace").rstrip("\r") for line in buffer.split(b"\n") if line]
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"{' '.join(cmd)}: exit {os.waitstatus_to_exitcode(status)}\n" + "\n".join(text[-40:]))
    # Log time of each sample: linear in wall time between two progress lines (samples after
    # the last line, the end of the log and the final optimisation, are left out).
    timed_samples = []
    for wall, rss in samples:
        for (w0, l0), (w1, l1) in zip(progress, progress[1:]):
            if w0 <= wall <= w1 and w1 > w0:
                timed_samples.append((l0 + (l1 - l0) * (wall - w0) / (w1 - w0), rss))
                break
    samples = timed_samples
    return samples, "\n".join(text), rusage.ru_maxrss / 1024.0, rusage.ru_utime + rusage.ru_stime


def at_or_before(samples, log_s):
    before = [s for s in samples if s[0] <= log_s]
    return before[-1][1] if before else None


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default=os.environ.get("BUILD_DIR", "build"))
    parser.add_argument("--bin", help="the binaries (default BUILD/bin)")
    parser.add_argument("--duration", type=float, default=1800.0, help="log length (s of log time)")
    parser.add_argument("--warmup", type=float, default=180.0, help="RSS growth is measured from here (s of log time)")
    parser.add_argument("--config", action="append", help="NAME=MAPPER_CONFIG (repeatable; default: trimmer off, sim.yaml)")
    args = parser.parse_args()
    configs = [tuple(c.split("=", 1)) for c in args.config] if args.config else DEFAULT_CONFIGS
    bin_dir = args.bin or f"{args.build}/bin"
    out_dir = f"{args.build}/bench/mapper_memory"
    os.makedirs(out_dir, exist_ok=True)
    log = f"{out_dir}/sim_long.{args.duration:g}s.lcmlog"
    truth = f"{out_dir}/sim_long.{args.duration:g}s.gt.tum"
    if not os.path.exists(log) or os.path.getmtime(f"{bin_dir}/cairn-sim") > os.path.getmtime(log):
        run([f"{bin_dir}/cairn-sim", "--config", f"{HERE}/sim_long.yaml", "--duration", str(args.duration), "-o", log + ".partial"])
        os.replace(log + ".partial", log)
    if not os.path.exists(truth) or os.path.getmtime(log) > os.path.getmtime(truth):
        run([f"{bin_dir}/cairn-trajectory", log, "--channel", "GROUND_TRUTH", "-o", truth])
    rows = []
    for name, config in configs:
        base = f"{out_dir}/{re.sub(r'[^A-Za-z0-9]+', '_', name).strip('_')}"
        samples, text, peak_mb, cpu_s = mapped([f"{bin_dir}/cairn-mapper", "--config", config, "--offline", log,
                                                "-o", f"{base}.out.lcmlog", "--trajectory-out", f"{base}.tum"])
        warm = at_or_before(samples, args.warmup)
        end = samples[-1][1] if samples else None
        summary = re.search(r"mapper: (\d+) scans, (\d+) nodes, (\d+) submaps, (\d+) loop closures", text)
        trimmed = re.search(r"(\d+) submaps and (\d+) nodes trimmed", text)
        grids = re.search(r"loop closure grids built (\d+) times, (\d+) MB held", text)
        m = re.search(r"ATE rmse ([\d.]+) m, heading rmse ([\d.]+) deg",
                      run([f"{bin_dir}/cairn-eval", "ate", "--trajectory", f"{base}.tum", "--ground-truth", truth]))
        rows.append({"name": name, "config": config, "log_s": args.duration, "warmup_s": args.warmup,
                     "rss_warmup_mb": warm, "rss_end_mb": end, "ratio": end / warm if warm and end else None,
                     "peak_rss_mb": peak_mb, "cpu_s": cpu_s,
                     "nodes": int(summary.group(2)), "submaps": int(summary.group(3)),
                     "loop_closures": int(summary.group(4)),
                     "submaps_trimmed": int(trimmed.group(1)) if trimmed else 0,
                     "nodes_trimmed": int(trimmed.group(2)) if trimmed else 0,
                     "loop_closure_grids_built": int(grids.group(1)) if grids else None,
                     "loop_closure_grids_mb": int(grids.group(2)) if grids else None,
                     "ate_m": float(m.group(1)), "heading_deg": float(m.group(2)),
                     "samples": [{"log_s": s[0], "rss_mb": round(s[1], 1)} for s in samples[:: max(1, len(samples) // 200)]]})
    print(f"| mapper config ({args.duration:g} s log) | RSS at {args.warmup:g} s (MB) | RSS at end (MB) | end / warm-up | "
          "peak RSS (MB) | nodes (trimmed) | submaps (trimmed) | loop closures | LC grids held (MB) | ATE rmse (m) | "
          "heading rmse (°) | CPU (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['name']} | {r['rss_warmup_mb']:.1f} | {r['rss_end_mb']:.1f} | {r['ratio']:.3f} | {r['peak_rss_mb']:.1f} | "
              f"{r['nodes']} ({r['nodes_trimmed']}) | {r['submaps']} ({r['submaps_trimmed']}) | {r['loop_closures']} | "
              f"{r['loop_closure_grids_mb']} | {r['ate_m']:.4f} | {r['heading_deg']:.3f} | {r['cpu_s']:.0f} |")
    with open(f"{args.build}/bench/mapper_memory.json", "w") as f:
        json.dump({"log": log, "bin": bin_dir, "duration_s": args.duration, "warmup_s": args.warmup, "rows": rows}, f, indent=1)
    print(f"JSON: {args.build}/bench/mapper_memory.json")


if __name__ == "__main__":
    main()
