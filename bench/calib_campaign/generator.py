"""The campaign's seeded generator: one simulated log per seed, its robot differing from the
declared one by 0-3 effects drawn at random magnitudes over wide ranges (below and above
what cairn-calibrate can detect), on one of two rigs in one of two worlds.

draw(seed) -> Case: the cairn-sim config (a dict written as YAML) and the truth, expressed
in cairn-calibrate's effect names and model parameters (report.json 'model_parameters').
"""

import math
import random

DURATION_S = 150.0

# The rigs: the sim config the log is made with and the cairn-calibrate config a user of
# that robot would declare. "sim" is cairn-sim's robot (RPLIDAR A2 with beam times, IMU,
# 50 Hz ticks); "mines" is shaped like the Mines exp1.dat robot (Hokuyo URG-04LX, 682
# beams over 240 deg, 4 m, no beam times, no IMU, ticks at the scan rate).
RIGS = {
    "sim": {"sim_config": "configs/sim.yaml", "calib_config": "configs/calib/sim", "imu": True,
            "beam_times": True, "scan_period_s": 0.1},
    "mines": {"sim_config": "configs/sim/calib_rig_mines.yaml", "calib_config": "configs/calib/mines", "imu": False,
              "beam_times": False, "scan_period_s": 0.1},
}

WORLDS = {
    "corridors": "configs/worlds/default.world",
    "warehouse": "bench/calib_campaign/worlds/warehouse.world",
}

# Routes: closed waypoint loops (driven lap after lap) and the rigs whose lidar can map
# them. The 4 m Hokuyo is kept out of the corridor world's long featureless corridors.
ROUTES = [
    ("corridors", "south_east_and_back", [[5, 5], [25, 5], [25, 13], [25, 5]], ["sim", "mines"]),
    ("corridors", "corridor_loop", [[5, 5], [25, 5], [25, 21], [5, 21]], ["sim"]),
    ("corridors", "hall", [[25, 13], [33, 13], [33, 18], [37.7, 18], [37.7, 23], [33, 23], [33, 27.8],
                           [29.3, 27.8], [29.3, 18], [33, 18], [33, 13]], ["sim", "mines"]),
    ("corridors", "east_and_hall", [[5, 5], [25, 5], [25, 13], [37, 13], [33, 13], [33, 22], [33, 13],
                                    [25, 13], [25, 5]], ["sim"]),
    ("warehouse", "west_block", [[2, 2], [13.5, 2], [13.5, 12], [2, 12]], ["sim", "mines"]),
    ("warehouse", "east_block", [[13.5, 7], [27.5, 7], [27.5, 17.5], [13.5, 17.5]], ["sim", "mines"]),
    ("warehouse", "middle_aisles", [[2, 7], [27.5, 7], [27.5, 12], [2, 12]], ["sim", "mines"]),
    ("warehouse", "south_block", [[13.5, 2], [27.5, 2], [27.5, 12], [13.5, 12]], ["sim", "mines"]),
    ("warehouse", "north_and_back", [[2, 17.5], [13.5, 17.5], [13.5, 2], [13.5, 17.5]], ["sim", "mines"]),
]

EFFECTS = ["wheel_radii", "track_width", "lidar_mount", "lidar_latency", "lidar_sweep", "region_slip", "range_scale",
           "range_bias", "gyro"]


def loguniform(rng, lo, hi):
    return math.exp(rng.uniform(math.log(lo), math.log(hi)))


def signed(rng, lo, hi):
    return rng.choice([-1.0, 1.0]) * loguniform(rng, lo, hi)


def effect_counts(seeds):
    """How many effects each seed's robot has: 40 % none, 20 % each one, two and three,
    shuffled within the seed list (so that every half has its share of clean logs)."""
    n = len(seeds)
    counts = [0] * (n - 3 * (n // 5)) + [1] * (n // 5) + [2] * (n // 5) + [3] * (n // 5)
    random.Random("counts-%d-%d" % (min(seeds), max(seeds))).shuffle(counts)
    return dict(zip(seeds, counts))


def polyline(waypoints, laps):
    points = [tuple(w) for w in waypoints] * laps + [tuple(waypoints[0])]
    return points


def path_samples(points, step=0.25):
    """(arclength, x, y, heading) along a polyline."""
    out, s = [], 0.0
    for (x0, y0), (x1, y1) in zip(points, points[1:]):
        length = math.hypot(x1 - x0, y1 - y0)
        heading = math.atan2(y1 - y0, x1 - x0)
        k = 0
        while k * step < length:
            u = k * step / length
            out.append((s + k * step, x0 + u * (x1 - x0), y0 + u * (y1 - y0), heading))
            k += 1
        s += length
    return out


def slip_box(rng, waypoints, speed_mps, duration_s):
    """A box on the route that the robot crosses in both halves of the log (by the time
    its path length takes at 80-100 % of the route speed), or None."""
    lap = sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(waypoints, waypoints[1:] + waypoints[:1]))
    samples = path_samples(polyline(waypoints, 1))
    good = []
    for s, x, y, heading in samples:
        visits_ok = True
        for speed in (0.8 * speed_mps, speed_mps):
            times = [(s + k * lap) / speed for k in range(20)]
            first = any(t < 0.42 * duration_s for t in times)
            second = any(0.58 * duration_s < t < 0.92 * duration_s for t in times)
            visits_ok = visits_ok and first and second and s > 3.0
        if visits_ok:
            good.append((x, y, heading))
    if not good:
        return None
    x, y, heading = rng.choice(good)
    along, across = rng.uniform(3.0, 7.0), 3.0
    horizontal = abs(math.cos(heading)) > 0.5
    half_x, half_y = (0.5 * along, 0.5 * across) if horizontal else (0.5 * across, 0.5 * along)
    return [round(x - half_x, 2), round(y - half_y, 2), round(x + half_x, 2), round(y + half_y, 2)]


def draw_route(rng, rig, world=None):
    world, name, waypoints, rigs = rng.choice([r for r in ROUTES if rig in r[3] and world in (None, r[0])])
    waypoints = [list(w) for w in waypoints]
    if rng.random() < 0.5:  # the other way round, from the same start
        waypoints = [waypoints[0]] + waypoints[1:][::-1]
    return world, name, waypoints


class Case:
    def __init__(self, seed):
        self.seed = seed
        self.sim = {}
        self.truth = {}  # cairn-calibrate effect name -> {model parameter: true value}
        self.injected = []  # the campaign's effect names
        self.rig = ""
        self.world = ""
        self.route = ""
        self.slip_box_world = None
        self.initial_pose = [0.0, 0.0, 0.0]


def draw(seed, count, repo, robot_of=None):
    """The log of one seed with `count` effects. robot_of: another case whose robot (rig,
    effects) and building (world) this log keeps, on a route drawn from this seed (transfer
    pairs)."""
    rng = random.Random("log-%d" % seed)
    case = Case(seed)
    if robot_of is None:
        case.rig = rng.choice(sorted(RIGS))
    else:
        case.rig = robot_of.rig
    rig = RIGS[case.rig]
    applicable = [e for e in EFFECTS if e != "gyro" or rig["imu"]]
    injected = sorted(rng.sample(applicable, count)) if robot_of is None else list(robot_of.injected)
    speed = rng.uniform(0.3, 0.7)
    for _ in range(100):  # a route on which a slip region (if any) is crossed in both halves
        world, route, waypoints = draw_route(rng, case.rig, None if robot_of is None else robot_of.world)
        box = slip_box(rng, waypoints, speed, DURATION_S)
        if "region_slip" not in injected or box is not None:
            break
        speed = min(0.7, speed + 0.05)
    case.world, case.route, case.injected = world, route, injected
    start, second = waypoints[0], waypoints[1]
    yaw = math.atan2(second[1] - start[1], second[0] - start[0])
    case.initial_pose = [float(start[0]), float(start[1]), yaw]
    effects = {}
    erng = random.Random("effects-%d" % (seed if robot_of is None else robot_of.seed))
    truth = {}
    latency, sweep = 0.0, 0.0
    for name in EFFECTS:  # every magnitude is drawn, so that adding an effect does not move the others
        m = loguniform(erng, 3e-4, 3e-2)
        phi = erng.uniform(0, 2 * math.pi)
        track = signed(erng, 1e-3, 0.1)
        mount_r, mount_dir, mount_yaw = loguniform(erng, 2e-3, 0.08), erng.uniform(0, 2 * math.pi), signed(
            erng, math.radians(0.05), math.radians(3.0))
        lat = loguniform(erng, 2e-3, 0.2)
        sw = loguniform(erng, 5e-3, 0.0999 * rig["scan_period_s"] / 0.1)
        slip = loguniform(erng, 0.01, 0.4)
        rscale = signed(erng, 3e-4, 3e-2)
        rbias = signed(erng, 1e-3, 0.06)
        gbias, gscale = signed(erng, 1e-4, 0.02), signed(erng, 5e-4, 0.05)
        if name not in injected:
            continue
        if name == "wheel_radii":
            sl, sr = 1 + m * math.cos(phi), 1 + m * math.sin(phi)
            effects.update(wheel_radius_scale_left=sl, wheel_radius_scale_right=sr)
            truth["wheel_radii"] = {"scale_left": sl, "scale_right": sr}
        elif name == "track_width":
            effects["track_width_scale"] = 1 + track
            truth["track_width"] = {"scale": 1 + track}
        elif name == "lidar_mount":
            x, y = mount_r * math.cos(mount_dir), mount_r * math.sin(mount_dir)
            effects["lidar_mount_offset_xyyaw"] = [x, y, mount_yaw]
            truth["lidar_mount"] = {"offset_x_m": x, "offset_y_m": y, "offset_yaw_rad": mount_yaw}
        elif name == "lidar_latency":
            latency = lat
            effects["lidar_latency_s"] = lat
        elif name == "lidar_sweep":
            sweep = sw
            effects["unstamped_sweep_s"] = sw
            truth["lidar_sweep"] = {"sweep_s": sw}
        elif name == "region_slip":
            case.slip_box_world = box
            effects["slip_regions"] = [{"name": "campaign", "box_xyxy_m": box, "slip_ratio": slip}]
            truth["region_slip"] = {"slip_ratio": slip}
        elif name == "range_scale":
            effects["range_scale"] = 1 + rscale
            truth["range_scale"] = {"scale": 1 + rscale}
        elif name == "range_bias":
            effects["range_bias_m"] = rbias
            truth["range_bias"] = {"bias_m": rbias}
        elif name == "gyro":
            effects.update(gyro_bias_radps=gbias, gyro_scale=1 + gscale)
            truth["gyro_bias_scale"] = {"bias_radps": gbias, "scale": 1 + gscale}
    # The scan stamp is the first beam's capture plus the latency; a stamped sweep's mean
    # beam time is known to the calibrator, an unstamped one's is not: the stamps are then
    # late by latency - sweep / 2 against the mean capture time.
    if latency > 0 or sweep > 0:
        truth["lidar_time_offset"] = {"offset_s": latency - 0.5 * sweep}
    case.truth = truth
    case.sim = {
        "extends": "%s/%s" % (repo, rig["sim_config"]),
        "seed": seed,
        "initial_pose_xyyaw": case.initial_pose,
        "world": {"segments_file": "%s/%s" % (repo, WORLDS[world]), "map_yaml": ""},
        "route": {"waypoints_xy_m": waypoints, "closed": True, "laps": 20, "speed_mps": round(speed, 3),
                  "lookahead_m": 0.6, "max_yaw_rate_radps": round(rng.uniform(0.6, 1.2), 3)},
        "effects": effects,
    }
    return case


def world_to_map(case, xy):
    """A world point in the frame SLAM's map starts in (the initial pose)."""
    x0, y0, yaw = case.initial_pose
    dx, dy = xy[0] - x0, xy[1] - y0
    c, s = math.cos(yaw), math.sin(yaw)
    return (c * dx + s * dy, -s * dx + c * dy)


def slip_box_map(case):
    if case.slip_box_world is None:
        return None
    b = case.slip_box_world
    corners = [world_to_map(case, p) for p in [(b[0], b[1]), (b[2], b[3]), (b[0], b[3]), (b[2], b[1])]]
    xs, ys = [p[0] for p in corners], [p[1] for p in corners]
    return [min(xs), min(ys), max(xs), max(ys)]
