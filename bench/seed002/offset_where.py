#!/usr/bin/env python3
"""Where along the route a trajectory's largest offset from the ground truth is.

    offset_where.py EST.tum GT.tum   ->  "t_s s_m x_m y_m max_m"

Both TUM files; the ground truth is interpolated at each estimated stamp, the estimate is
aligned to it in SE(2) (least squares, as cairn-eval ate), and the pose farthest from the
truth is reported: its time from the start (s), its distance along the driven route (m),
its true position (m) and the offset (m). Standard library only."""
import bisect
import math
import sys


def load(path):
    poses = []
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        f = line.split()
        poses.append((float(f[0]), float(f[1]), float(f[2])))
    return poses


def main(est_path, gt_path):
    est, gt = load(est_path), load(gt_path)
    stamps = [g[0] for g in gt]
    pairs = []
    for t, x, y in est:
        i = bisect.bisect_left(stamps, t)
        if 0 < i < len(gt):
            a, b = gt[i - 1], gt[i]
            u = (t - a[0]) / (b[0] - a[0])
            pairs.append((t, (x, y), (a[1] + u * (b[1] - a[1]), a[2] + u * (b[2] - a[2]))))
    n = len(pairs)
    pc = [sum(p[1][k] for p in pairs) / n for k in (0, 1)]
    qc = [sum(p[2][k] for p in pairs) / n for k in (0, 1)]
    dot = cross = 0.0
    for _, p, q in pairs:
        ax, ay, bx, by = p[0] - pc[0], p[1] - pc[1], q[0] - qc[0], q[1] - qc[1]
        dot += ax * bx + ay * by
        cross += ax * by - ay * bx
    th = math.atan2(cross, dot)
    c, s = math.cos(th), math.sin(th)
    best, along, prev = None, 0.0, None
    for t, p, q in pairs:
        if prev is not None:
            along += math.hypot(q[0] - prev[0], q[1] - prev[1])
        prev = q
        ax, ay = p[0] - pc[0], p[1] - pc[1]
        e = math.hypot(c * ax - s * ay + qc[0] - q[0], s * ax + c * ay + qc[1] - q[1])
        if best is None or e > best[4]:
            best = (t - pairs[0][0], along, q[0], q[1], e)
    print("%.1f %.2f %.2f %.2f %.4f" % best)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
