#!/usr/bin/env bash
# cairn-mapper offline over a simulated log with people about (configs/sim/people.yaml):
# the final map has no trail where the two walkers went, while the person who stood still
# is in it, as any obstacle would be (so the check can see a person when one stays).
set -u
source "$(dirname "$0")/../support/offline_slam.sh" "$1" mapper_people

simulate configs/sim/people.yaml 170
"$bin/cairn-mapper" --config configs/mapper/sim.yaml --offline "$tmp/sim.lcmlog" -o "$tmp/map.lcmlog" \
  --map-out "$tmp/map.yaml" >"$tmp/mapper.txt" 2>&1 || { cat "$tmp/mapper.txt"; fail "cairn-mapper"; }
python3 - "$tmp/map.yaml" "$tmp/gt.tum" <<'PY' || fail "the map keeps a trail of the walkers, or misses the person standing"
import math, os, sys

# The map frame is the robot's first pose: world points are moved into it.
first = next(l for l in open(sys.argv[2]) if not l.startswith("#")).split()
x0, y0, qz, qw = (float(first[i]) for i in (1, 2, 6, 7))
yaw0 = 2 * math.atan2(qz, qw)
def to_map(x, y):
    dx, dy = x - x0, y - y0
    return math.cos(yaw0) * dx + math.sin(yaw0) * dy, -math.sin(yaw0) * dx + math.cos(yaw0) * dy

def load(yaml_path):
    meta = {}
    for line in open(yaml_path):
        if ":" in line:
            k, v = line.split(":", 1)
            meta[k.strip()] = v.strip()
    origin = [float(v) for v in meta["origin"].strip("[]").split(",")[:2]]
    res = float(meta["resolution"])
    with open(os.path.join(os.path.dirname(yaml_path), meta["image"]), "rb") as f:
        data = f.read()
    # P5: magic, width height, maxval, then bytes (row 0 at the top).
    fields, i = [], 0
    while len(fields) < 4:
        while data[i:i + 1].isspace(): i += 1
        if data[i:i + 1] == b"#":
            while data[i:i + 1] != b"\n": i += 1
            continue
        j = i
        while not data[j:j + 1].isspace(): j += 1
        fields.append(data[i:j]); i = j
    w, h = int(fields[1]), int(fields[2])
    pixels = data[i + 1:]
    thresh = float(meta.get("occupied_thresh", "0.65"))
    def occupied(x, y):
        x, y = to_map(x, y)
        cx, cy = int((x - origin[0]) / res), int((y - origin[1]) / res)
        if not (0 <= cx < w and 0 <= cy < h): return False
        p = pixels[(h - 1 - cy) * w + cx]
        return (255 - p) / 255.0 > thresh
    return occupied, res

occupied, res = load(sys.argv[1])
def count(x0, x1, y0, y1):
    n = total = 0
    x = x0
    while x <= x1:
        y = y0
        while y <= y1:
            total += 1; n += occupied(x, y); y += res
        x += res
    return n, total

corridor = count(8.5, 21.5, 4.3, 4.6)   # the corridor walker's band, 0.3 m clear of the wall
hall = count(30.0, 37.0, 27.3, 27.7)    # the far side of the hall
standing = count(29.2, 29.8, 22.7, 23.3)
print(f"occupied cells: corridor walker {corridor[0]}/{corridor[1]}, hall walker {hall[0]}/{hall[1]}, "
      f"person standing {standing[0]}/{standing[1]}")
assert corridor[0] <= 0.01 * corridor[1], "trail in the corridor"
assert hall[0] <= 0.01 * hall[1], "trail in the hall"
assert standing[0] >= 3, "the person standing is not in the map"
PY
echo "mapper people: ok"
