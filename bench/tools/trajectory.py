#!/usr/bin/env python3
"""TUM trajectories (`cairn-trajectory`, `--trajectory-out`) and SE(2) poses for the bench scripts.

    from trajectory import read_tum        # with bench/tools on sys.path
    trajectory.py first-pose FILE.tum      # prints "x y yaw" of the first pose

A TUM line is `t x y z qx qy qz qw`; cairn's are planar, so a pose here is (t, x, y, yaw) with
yaw = 2 atan2(qz, qw) as written (not wrapped). Standard library only.
"""
import math
import sys


def read_tum(path):
    """Every pose of a TUM file as (t, x, y, yaw), in file order; '#' lines and blank lines skipped."""
    poses = []
    with open(path) as f:
        for line in f:
            parts = line.split()
            if not parts or parts[0].startswith("#"):
                continue
            v = [float(x) for x in parts]
            poses.append((v[0], v[1], v[2], 2.0 * math.atan2(v[6], v[7])))
    return poses


def wrap(a):
    """An angle in (-pi, pi]."""
    return math.atan2(math.sin(a), math.cos(a))


def compose(a, b):
    """a * b for SE(2) poses (x, y, yaw)."""
    x, y, t = a
    c, s = math.cos(t), math.sin(t)
    return (x + c * b[0] - s * b[1], y + s * b[0] + c * b[1], wrap(t + b[2]))


def inverse(a):
    x, y, t = a
    c, s = math.cos(t), math.sin(t)
    return (-(c * x + s * y), s * x - c * y, wrap(-t))


def between(a, b):
    """a^-1 * b."""
    return compose(inverse(a), b)


def main(argv):
    if len(argv) != 3 or argv[1] != "first-pose":
        sys.exit("usage: trajectory.py first-pose FILE.tum")
    poses = read_tum(argv[2])
    if not poses:
        sys.exit(f"{argv[2]}: no pose")
    _, x, y, yaw = poses[0]
    print(repr(x), repr(y), repr(yaw))


if __name__ == "__main__":
    main(sys.argv)
