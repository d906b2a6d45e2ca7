// cairn dashboard page: msgpack frames from /ws (the live bus, or a log played back for this
// page), drawn on a canvas in the view's fixed frame; clicks become goals, the pad drives.
"use strict";

const poseColors = { POSE_MAP: "#d62728", POSE_ODOM: "#1f77b4", GROUND_TRUTH: "#2ca02c", POSE_LOCALIZED: "#9467bd" };
const poseNames = { POSE_MAP: "SLAM pose", POSE_ODOM: "odometry", GROUND_TRUTH: "ground truth", POSE_LOCALIZED: "localized" };
const colors = { scan: "#e6550d", path: "#ff7f0e", trajectory: "#8c564b", goal: "#e377c2", refused: "#c62828",
                 markers: "#17becf", sonar: "#bcbd22", costmap: "#b000b0", tf: "#444" };
const layerList = [
  ["map", "map (MAP)"], ["costmap", "costmap"], ["scan", "scan"], ["trajectories", "trajectories"],
  ["poses", "poses"], ["covariance", "covariance"], ["path", "planned path"], ["goal", "goal"],
  ["markers", "markers"], ["sonar", "sonar"], ["frames", "frames (TF)"],
];
const refusedStates = new Set(["rejected", "no_path", "failed", "no_map", "stale_input"]);

const state = freshState();
function freshState() {
  return { grids: {}, scan: null, poses: {}, trails: {}, paths: {}, goal: null, planner: null, sonar: null, markers: null,
           tf: [], align: null, commands: {} };
}
let hello = null;            // the server's hello: session, authorized, logger_command ...
let mode = "live";           // or "playback"
let processes = [];
const layers = JSON.parse(localStorage.getItem("cairn-layers") || "{}");
for (const [name] of layerList) if (!(name in layers)) layers[name] = true;
const series = new Map();    // "CHANNEL path" -> { channel, path, ts, vs, color }; kept across reloads
// Counters for tests and for the curious (window.cairnStats in the console).
const stats = (window.cairnStats = { frames: 0, scans: 0, tiles: 0, goals: 0, channels: [], processes: [], drawn: {},
                                     record: "", connection: "", errors: [], notices: [], mode, playback: null,
                                     poses: state.poses, plot: { series: 0, points: 0, axes: false }, planner: null });

const canvas = document.getElementById("map");
const ctx = canvas.getContext("2d");
const view = { scale: 20, cx: 15, cy: 13, fitted: false };  // pixels per metre, world point at the centre
let socket = null;
// Actions need the dashboard's token (the URL scripts/run.sh prints: ?token=...). It is kept
// for this tab only and taken out of the address bar, so it ends up in no history or screenshot.
const token = (() => {
  const params = new URLSearchParams(location.search);
  const given = params.get("token");
  if (given) {
    sessionStorage.setItem("cairn-token", given);
    params.delete("token");
    const rest = params.toString();
    history.replaceState(null, "", location.pathname + (rest ? `?${rest}` : "") + location.hash);
  }
  return given || sessionStorage.getItem("cairn-token") || "";
})();

// ---- connection and errors -------------------------------------------------------------

function setConnection(text, ok) {
  const el = document.getElementById("connection");
  el.textContent = text;
  el.className = ok ? "good" : "bad";
  stats.connection = text;
}

// A page that cannot work says so where "connected" would be, not only in the console.
function pageError(message) {
  stats.errors.push(message);
  setConnection(`page error: ${message}`, false);
}
window.addEventListener("error", (e) => pageError(e.message || String(e)));

function connect() {
  if (typeof MessagePack === "undefined") {
    return pageError("vendor/msgpack.min.js did not load, the page cannot read the dashboard's frames");
  }
  socket = new WebSocket(`ws://${location.host}/ws` + (token ? `?token=${encodeURIComponent(token)}` : ""));
  socket.binaryType = "arraybuffer";
  socket.onopen = () => setConnection("waiting for the dashboard…", false);
  socket.onclose = () => { hello = null; setConnection("disconnected", false); setTimeout(connect, 1000); };
  socket.onmessage = (event) => {
    let frame;
    try { frame = MessagePack.decode(new Uint8Array(event.data)); } catch (e) { return pageError(`undecodable frame: ${e.message}`); }
    onFrame(frame);
  };
}

function send(request) {
  if (socket && socket.readyState === WebSocket.OPEN) socket.send(JSON.stringify(request));
}

function notice(level, text) {
  stats.notices.push(text);
  const box = document.createElement("div");
  box.className = `notice ${level}`;
  box.textContent = text;
  document.getElementById("notices").appendChild(box);
  setTimeout(() => box.remove(), 6000);
}

// ---- frames -----------------------------------------------------------------------------

const typed = (Type, bytes) => new Type(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength));
const floats = (bytes) => typed(Float32Array, bytes);
const doubles = (bytes) => typed(Float64Array, bytes);

function onFrame(f) {
  stats.frames++;
  switch (f.t) {
    case "hello": onHello(f); break;
    case "reset": onReset(f); break;
    case "notice": if (!plotWaits(f.text)) notice(f.level, f.text); break;
    case "align": state.align = { fixed: f.fixed, frames: Object.fromEntries(f.frames.map((a) => [a.frame, a])) }; break;
    case "scan": state.scan = { frame: f.frame, ranges: floats(f.ranges), angles: floats(f.angles), max: f.range_max_m }; stats.scans++; break;
    case "pose": onPose(f); break;
    case "path": state.paths[f.channel] = { frame: f.frame, xs: floats(f.xs), ys: floats(f.ys), yaws: floats(f.yaws) }; break;
    case "grid_info": state.grids[f.channel] = { info: f, tiles: new Map() }; fitView(f); break;
    case "tile": onTile(f); break;
    case "goal": state.goal = f; break;
    case "planner": onPlanner(f); break;
    case "sonar": state.sonar = { ...f, ranges: floats(f.ranges), angles: floats(f.angles), xs: floats(f.xs), ys: floats(f.ys) }; break;
    case "markers": state.markers = f; break;
    case "tf": state.tf = f.transforms; break;
    case "cmd": state.commands[f.channel] = f; break;
    case "channels": stats.channels = f.rows; fillTable("channels", f.rows, channelRow); fillChannelChoice(f.rows); retryWaitingPlots(f.rows); break;
    case "processes": processes = stats.processes = f.rows; fillProcesses(f.rows); updateRecord(); break;
    case "status": fillTable("status", f.rows, statusRow); break;
    case "fusion": fillTable("fusion", f.inputs, (r) => cells(document.createElement("tr"), [r.input, r.fused, r.rejected, r.nis_per_dof])); break;
    case "slam":
      document.getElementById("slam").textContent =
        `${f.algorithm}: ${f.scans} scans, ${f.nodes} nodes, ${f.submaps} submaps, ${f.loop_closures} loop closures, ` +
        `${f.optimizations} optimisations, local SLAM p99 ${f.latency_p99_ms.toFixed(1)} ms`;
      break;
    case "fields": onFields(f); break;
    case "plot": onPlot(f); break;
    case "logs": onLogs(f); break;
    case "playback": onPlayback(f); break;
  }
}

function onHello(f) {
  hello = f;
  setConnection("connected", true);
  document.getElementById("access").textContent = f.authorized ? "" : "view only (open the URL with ?token=… to act)";
  for (const b of document.querySelectorAll("#teleop button")) b.disabled = !f.authorized;
  resubscribePlots();
  send({ type: "logs" });
  updateRecord();
}

// A seek, or a switch between live and playback: what was shown belongs to another time.
function onReset(f) {
  const changed = f.mode !== mode;
  Object.assign(state, freshState());
  stats.poses = state.poses;
  mode = stats.mode = f.mode;
  const badge = document.getElementById("mode");
  badge.textContent = mode;
  badge.className = mode;
  if (mode === "live") document.getElementById("playback-state").textContent = "live: the bus";
  for (const s of series.values()) { s.ts = []; s.vs = []; }
  const planner = document.getElementById("planner");
  planner.className = "panel";
  planner.textContent = "no PLANNER_STATUS yet";
  if (changed) resubscribePlots();
  if (changed || mode === "playback") view.fitted = false;  // centre again on the map, or the robot at the new time
}

function onPose(f) {
  state.poses[f.channel] = f;
  if (!view.fitted) {  // no map to centre on (yet): centre on the robot
    const p = inFixed(f.frame, f);
    view.cx = p.x;
    view.cy = p.y;
    view.fitted = "pose";
  }
  const trail = (state.trails[f.channel] = state.trails[f.channel] || { frame: f.frame, xs: [], ys: [] });
  const n = trail.xs.length;
  if (n === 0 || Math.hypot(f.x - trail.xs[n - 1], f.y - trail.ys[n - 1]) > 0.05) {
    trail.xs.push(f.x);
    trail.ys.push(f.y);
    if (trail.xs.length > 5000) { trail.xs.shift(); trail.ys.shift(); }
  }
  trail.frame = f.frame;
}

function onTile(f) {
  const grid = state.grids[f.channel];
  if (!grid) return;
  grid.tiles.set(`${f.tx}:${f.ty}`, tileImage(f, f.channel === "COSTMAP"));
  stats.tiles++;
}

function onPlanner(f) {
  state.planner = stats.planner = f;
  const el = document.getElementById("planner");
  const refused = refusedStates.has(f.state);
  el.className = `panel${refused ? " refused" : ""}`;
  el.innerHTML = "";
  const line = (text) => { const d = document.createElement("div"); d.textContent = text; el.appendChild(d); };
  line(`planner: ${f.state}${f.reason ? ` — ${f.reason}` : ""}`);
  line(`last plan: ${f.plan_status}${f.planner ? ` (${f.planner}, ${(1e3 * f.plan_time_s).toFixed(0)} ms)` : ""}`);
  if (f.active) line(`path ${f.path_length_m.toFixed(2)} m, goal ${f.distance_to_goal_m.toFixed(2)} m away, ${f.replans} replans`);
  line(`goals accepted ${f.goals_accepted}, refused ${f.goals_rejected}`);
}

function tileImage(f, costmap) {
  const image = new ImageData(f.w, f.h);
  for (let y = 0; y < f.h; y++) {
    for (let x = 0; x < f.w; x++) {
      const v = (f.cells[y * f.w + x] << 24) >> 24;  // int8
      const i = ((f.h - 1 - y) * f.w + x) * 4;  // grid rows go up, image rows go down
      if (costmap) {  // a tint where it costs, transparent where it is free or unknown
        image.data[i] = 176; image.data[i + 1] = 0; image.data[i + 2] = 176;
        image.data[i + 3] = v > 0 ? Math.round(40 + 1.6 * v) : 0;
      } else {
        const shade = v < 0 ? 176 : Math.round(255 - 2.55 * v);
        image.data[i] = image.data[i + 1] = image.data[i + 2] = shade;
        image.data[i + 3] = 255;
      }
    }
  }
  const tile = document.createElement("canvas");
  tile.width = f.w;
  tile.height = f.h;
  tile.getContext("2d").putImageData(image, 0, 0);
  return { canvas: tile, tx: f.tx, ty: f.ty, w: f.w, h: f.h };
}

// The first map centres the view on it.
function fitView(info) {
  if (view.fitted === "map" || info.channel !== "MAP") return;
  view.fitted = "map";
  view.cx = info.origin_x + 0.5 * info.width * info.resolution;
  view.cy = info.origin_y + 0.5 * info.height * info.resolution;
  const w = canvas.clientWidth || 800, h = canvas.clientHeight || 600;
  view.scale = Math.max(2, Math.min(400, 0.9 * Math.min(w / (info.width * info.resolution), h / (info.height * info.resolution))));
}

// ---- frames of reference ----------------------------------------------------------------

const identity = { x: 0, y: 0, yaw: 0 };
const compose = (a, b) => ({ x: a.x + Math.cos(a.yaw) * b.x - Math.sin(a.yaw) * b.y,
                             y: a.y + Math.sin(a.yaw) * b.x + Math.cos(a.yaw) * b.y, yaw: a.yaw + b.yaw });

// How a frame is put into the view's fixed frame: identity for the fixed frame itself, the
// alignment by first pose the server made, else drawn as it is (and labelled so).
function placement(frame) {
  const fixed = state.align ? state.align.fixed : "map";
  if (!frame || frame === fixed) return { T: identity, note: frame || fixed };
  const a = state.align && state.align.frames[frame];
  if (a) {
    return { T: a, note: `${frame}, aligned to ${fixed} by the first pose (${a.channel} on ${a.reference_channel})` };
  }
  return { T: identity, note: `${frame}, its own frame (no pose in both yet)` };
}

function inFixed(frame, p) { return compose(placement(frame).T, p); }
// Where a pose channel is drawn, in the fixed frame (for tests and the console).
window.cairnPlaced = (channel) => (state.poses[channel] ? inFixed(state.poses[channel].frame, state.poses[channel]) : null);

function mountOf(child) {
  const t = state.tf.find((m) => m.child === child);
  return t ? { x: t.x, y: t.y, yaw: t.yaw } : identity;
}

// The robot's pose in the fixed frame for what it carries (scan, sonar, markers).
function robotPose() {
  for (const channel of ["POSE_MAP", "POSE_LOCALIZED", "POSE_ODOM", "GROUND_TRUTH"]) {
    const p = state.poses[channel];
    if (p) return { pose: inFixed(p.frame, p), channel };
  }
  return null;
}

// ---- drawing ----------------------------------------------------------------------------

// World (x right, y up) to canvas pixels and back.
const toScreen = (x, y) => [canvas.width / 2 + (x - view.cx) * view.scale, canvas.height / 2 - (y - view.cy) * view.scale];
const toWorld = (px, py) => [view.cx + (px - canvas.width / 2) / view.scale, view.cy - (py - canvas.height / 2) / view.scale];

function draw() {
  canvas.width = canvas.clientWidth;
  canvas.height = canvas.clientHeight;
  ctx.fillStyle = "#8c8c8c";
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  const drawn = {};
  const layer = (name, fn) => { drawn[name] = layers[name] ? fn() || 0 : 0; };
  layer("map", () => drawGrid("MAP"));
  layer("costmap", () => drawGrid("COSTMAP"));
  layer("trajectories", drawTrajectories);
  layer("path", () => (state.paths.PATH ? drawPolyline(state.paths.PATH, colors.path, 2.5) : 0));
  layer("scan", drawScan);
  layer("sonar", drawSonar);
  layer("markers", drawMarkers);
  layer("frames", drawFrames);
  layer("covariance", drawCovariances);
  layer("poses", () => Object.entries(state.poses).reduce((n, [c, p]) => n + drawRobot(inFixed(p.frame, p), poseColors[c] || "#000"), 0));
  layer("goal", drawGoal);
  drawDragPreview();
  stats.drawn = drawn;
  requestAnimationFrame(draw);
}

function drawGrid(channel) {
  const grid = state.grids[channel];
  if (!grid) return 0;
  const m = grid.info;
  const T = placement(m.frame).T;
  ctx.imageSmoothingEnabled = false;
  for (const tile of grid.tiles.values()) {
    const corner = compose(T, { x: m.origin_x + tile.tx * m.tile * m.resolution, y: m.origin_y + (tile.ty * m.tile + tile.h) * m.resolution, yaw: 0 });
    const [px, py] = toScreen(corner.x, corner.y);
    ctx.drawImage(tile.canvas, px, py, tile.w * m.resolution * view.scale, tile.h * m.resolution * view.scale);
  }
  return grid.tiles.size;
}

function drawPolyline(path, color, width) {
  const T = placement(path.frame).T;
  ctx.strokeStyle = color;
  ctx.lineWidth = width;
  ctx.beginPath();
  for (let i = 0; i < path.xs.length; i++) {
    const p = compose(T, { x: path.xs[i], y: path.ys[i], yaw: 0 });
    const [px, py] = toScreen(p.x, p.y);
    if (i === 0) ctx.moveTo(px, py); else ctx.lineTo(px, py);
  }
  ctx.stroke();
  return path.xs.length;
}

function drawTrajectories() {
  let n = state.paths.TRAJECTORY ? drawPolyline(state.paths.TRAJECTORY, colors.trajectory, 1.5) : 0;
  ctx.setLineDash([4, 3]);
  for (const [channel, trail] of Object.entries(state.trails)) n += drawPolyline(trail, poseColors[channel] || "#000", 1);
  ctx.setLineDash([]);
  return n;
}

function drawScan() {
  // Without any pose yet the scan is drawn about the fixed frame's origin (as the legend says).
  const robot = robotPose() || { pose: identity };
  if (!state.scan) return 0;
  const sensor = compose(robot.pose, mountOf(state.scan.frame));
  ctx.fillStyle = colors.scan;
  const { ranges, angles, max } = state.scan;
  let n = 0;
  for (let i = 0; i < ranges.length; i++) {
    const r = ranges[i];
    if (!(r > 0 && r <= max)) continue;
    const a = sensor.yaw + angles[i];
    const [px, py] = toScreen(sensor.x + r * Math.cos(a), sensor.y + r * Math.sin(a));
    ctx.fillRect(px - 1, py - 1, 2.5, 2.5);
    n++;
  }
  return n;
}

function drawSonar() {
  const robot = robotPose();
  const s = state.sonar;
  if (!s || !robot) return 0;
  ctx.fillStyle = `${colors.sonar}66`;
  ctx.strokeStyle = colors.sonar;
  for (let i = 0; i < s.ranges.length; i++) {
    const at = compose(robot.pose, { x: s.xs[i], y: s.ys[i], yaw: s.angles[i] });
    const echo = s.ranges[i] <= s.range_max_m;
    const r = echo ? s.ranges[i] : s.range_max_m;
    const [px, py] = toScreen(at.x, at.y);
    ctx.beginPath();
    ctx.moveTo(px, py);
    ctx.arc(px, py, r * view.scale, -at.yaw - s.fov / 2, -at.yaw + s.fov / 2);
    ctx.closePath();
    if (echo) ctx.fill(); else ctx.stroke();
  }
  return s.ranges.length;
}

function drawMarkers() {
  const robot = robotPose();
  const m = state.markers;
  if (!m || !robot) return 0;
  const camera = compose(robot.pose, mountOf(m.frame));
  ctx.fillStyle = colors.markers;
  ctx.font = "11px sans-serif";
  for (const marker of m.markers) {
    const p = compose(camera, { x: marker.forward, y: marker.left, yaw: 0 });
    const [px, py] = toScreen(p.x, p.y);
    ctx.fillRect(px - 4, py - 4, 8, 8);
    ctx.fillText(`#${marker.id}`, px + 6, py - 4);
  }
  return m.markers.length;
}

function drawFrames() {
  const robot = robotPose();
  if (!robot) return 0;
  ctx.strokeStyle = colors.tf;
  ctx.fillStyle = colors.tf;
  ctx.font = "10px sans-serif";
  for (const t of state.tf) {
    const p = compose(robot.pose, mountOf(t.child));
    const [px, py] = toScreen(p.x, p.y);
    const [qx, qy] = toScreen(p.x + 0.15 * Math.cos(p.yaw), p.y + 0.15 * Math.sin(p.yaw));
    ctx.beginPath(); ctx.moveTo(px, py); ctx.lineTo(qx, qy); ctx.stroke();
    ctx.fillText(t.child, px + 3, py + 10);
  }
  return state.tf.length;
}

// The 95 % ellipse of each pose's (x, y) covariance.
function drawCovariances() {
  let n = 0;
  for (const [channel, p] of Object.entries(state.poses)) {
    if (!(p.cxx > 0 && p.cyy > 0)) continue;
    const T = placement(p.frame).T;
    const c = inFixed(p.frame, p);
    const mean = (p.cxx + p.cyy) / 2, diff = (p.cxx - p.cyy) / 2;
    const root = Math.sqrt(diff * diff + p.cxy * p.cxy);
    const k = Math.sqrt(5.991);
    const a = k * Math.sqrt(mean + root), b = k * Math.sqrt(Math.max(0, mean - root));
    const angle = 0.5 * Math.atan2(2 * p.cxy, p.cxx - p.cyy) + T.yaw;
    const [px, py] = toScreen(c.x, c.y);
    ctx.strokeStyle = poseColors[channel] || "#000";
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.ellipse(px, py, Math.max(1, a * view.scale), Math.max(1, b * view.scale), -angle, 0, 2 * Math.PI);
    ctx.stroke();
    n++;
  }
  return n;
}

function arrow(x, y, yaw, length, color, width) {
  const [px, py] = toScreen(x, y);
  const [qx, qy] = toScreen(x + length * Math.cos(yaw), y + length * Math.sin(yaw));
  ctx.strokeStyle = color;
  ctx.lineWidth = width;
  ctx.beginPath(); ctx.moveTo(px, py); ctx.lineTo(qx, qy); ctx.stroke();
  const head = Math.atan2(qy - py, qx - px);
  ctx.beginPath();
  ctx.moveTo(qx, qy);
  ctx.lineTo(qx - 9 * Math.cos(head - 0.4), qy - 9 * Math.sin(head - 0.4));
  ctx.lineTo(qx - 9 * Math.cos(head + 0.4), qy - 9 * Math.sin(head + 0.4));
  ctx.closePath();
  ctx.fillStyle = color;
  ctx.fill();
}

// The goal, its tolerance and heading; a refused goal says why, on the map.
function drawGoal() {
  const g = state.goal;
  if (!g) return 0;
  const p = inFixed(g.frame, { x: g.x, y: g.y, yaw: g.yaw });
  const refused = state.planner && refusedStates.has(state.planner.state) && state.planner.utime >= g.utime;
  const color = refused ? colors.refused : colors.goal;
  const [px, py] = toScreen(p.x, p.y);
  ctx.strokeStyle = color;
  ctx.lineWidth = 2;
  ctx.beginPath();
  ctx.arc(px, py, Math.max(5, g.tolerance * view.scale), 0, 2 * Math.PI);
  ctx.stroke();
  if (g.has_yaw) arrow(p.x, p.y, p.yaw, Math.max(0.5, 30 / view.scale), color, 2);
  if (refused) {
    const text = `goal refused: ${state.planner.reason || state.planner.state} (${state.planner.plan_status})`;
    ctx.font = "bold 13px sans-serif";
    const w = ctx.measureText(text).width;
    ctx.fillStyle = "#fffe";
    ctx.fillRect(px + 10, py - 24, w + 10, 20);
    ctx.fillStyle = colors.refused;
    ctx.fillText(text, px + 15, py - 9);
    stats.refusal = text;
  } else {
    stats.refusal = "";
  }
  return 1;
}

function drawRobot(pose, color) {
  const [px, py] = toScreen(pose.x, pose.y);
  const s = Math.max(6, 0.3 * view.scale);
  ctx.save();
  ctx.translate(px, py);
  ctx.rotate(-pose.yaw);
  ctx.fillStyle = color;
  ctx.beginPath();
  ctx.moveTo(s, 0);
  ctx.lineTo(-s * 0.6, s * 0.5);
  ctx.lineTo(-s * 0.6, -s * 0.5);
  ctx.closePath();
  ctx.fill();
  ctx.restore();
  return 1;
}

// ---- layers and legend ------------------------------------------------------------------

function buildLayers() {
  const box = document.getElementById("layers");
  for (const [name, label] of layerList) {
    const l = document.createElement("label");
    const input = document.createElement("input");
    input.type = "checkbox";
    input.checked = layers[name];
    input.dataset.layer = name;
    input.onchange = () => { layers[name] = input.checked; localStorage.setItem("cairn-layers", JSON.stringify(layers)); updateLegend(); };
    l.append(input, ` ${label}`);
    box.appendChild(l);
  }
}

// Everything drawn, with its colour and the frame it came from.
function updateLegend() {
  const entries = [];
  const add = (layer, color, text) => { if (layers[layer]) entries.push([color, text]); };
  const fixed = state.align ? state.align.fixed : "map";
  if (state.grids.MAP) add("map", "#fff", `map: white free, black occupied, grey unknown (${placement(state.grids.MAP.info.frame).note})`);
  if (state.grids.COSTMAP) add("costmap", colors.costmap, "costmap: inflated obstacles");
  for (const [channel, p] of Object.entries(state.poses)) {
    add("poses", poseColors[channel] || "#000", `${poseNames[channel] || channel} (${channel}, ${placement(p.frame).note})`);
  }
  if (Object.keys(state.poses).length) add("covariance", "#000", "ellipses: 95 % of each pose's (x, y) covariance");
  if (Object.keys(state.trails).length) add("trajectories", "#555", "dashed: where each pose has been");
  if (state.paths.TRAJECTORY) add("trajectories", colors.trajectory, `SLAM trajectory (TRAJECTORY, ${placement(state.paths.TRAJECTORY.frame).note})`);
  if (state.paths.PATH) add("path", colors.path, `planned path (PATH, ${placement(state.paths.PATH.frame).note})`);
  if (state.goal) add("goal", colors.goal, `goal: circle = tolerance, arrow = heading (${placement(state.goal.frame).note}); red when refused`);
  const robot = robotPose();
  if (state.scan) add("scan", colors.scan, `lidar scan (${state.scan.frame} on ${robot ? robot.channel : "the origin: no pose yet"})`);
  if (state.sonar) add("sonar", colors.sonar, "sonar: filled = echo, outline = none");
  if (state.markers) add("markers", colors.markers, `markers seen by the camera (${state.markers.frame})`);
  if (state.tf.length) add("frames", colors.tf, "sensor mounts (TF_STATIC)");
  const box = document.getElementById("legend");
  box.innerHTML = "";
  const head = document.createElement("div");
  head.innerHTML = `<b>Legend</b> · fixed frame: ${fixed}`;
  box.appendChild(head);
  for (const [color, text] of entries) {
    const d = document.createElement("div");
    const sw = document.createElement("span");
    sw.className = "swatch";
    sw.style.background = color;
    sw.style.border = "1px solid #888";
    d.append(sw, text);
    box.appendChild(d);
  }
  stats.legend = entries.map((e) => e[1]);
}

// ---- tables -----------------------------------------------------------------------------

function fillTable(id, rows, render) {
  const body = document.querySelector(`#${id} tbody`);
  body.innerHTML = "";
  for (const row of rows) body.appendChild(render(row));
}

function cells(tr, values) {
  for (const v of values) {
    const td = document.createElement("td");
    if (typeof v === "number") { td.className = "num"; td.textContent = Number.isInteger(v) ? v : v.toFixed(1); }
    else td.textContent = v;
    tr.appendChild(td);
  }
  return tr;
}

function channelRow(r) {
  const tr = cells(document.createElement("tr"), [r.channel, r.type, r.count, r.hz, r.kBps, r.age_s]);
  tr.dataset.channel = r.channel;
  if (r.age_s > 2) tr.className = "stale";
  return tr;
}

function statusRow(r) {
  return cells(document.createElement("tr"), [r.name, r.state, Math.round(r.uptime_s), r.dropped, r.errors]);
}

// Rows stay in place and only their cells change, so that a button is never swapped out
// under the pointer by the next second's table.
function fillProcesses(rows) {
  const body = document.querySelector("#processes tbody");
  const old = new Map([...body.children].map((tr) => [tr.dataset.name, tr]));
  rows.forEach((r, i) => {
    let tr = old.get(r.name);
    if (!tr) tr = processRow(r);
    old.delete(r.name);
    const values = [r.name, r.host, r.state, r.pid, r.restarts, r.cpu, r.rss_mb];
    values.forEach((v, j) => {
      const text = typeof v === "number" ? (Number.isInteger(v) ? String(v) : v.toFixed(1)) : v;
      if (tr.children[j].textContent !== text) tr.children[j].textContent = text;
    });
    tr.title = r.error || "";
    if (body.children[i] !== tr) body.insertBefore(tr, body.children[i] || null);
  });
  for (const tr of old.values()) tr.remove();
}

function processRow(r) {
  const tr = cells(document.createElement("tr"), [r.name, r.host, r.state, r.pid, r.restarts, r.cpu, r.rss_mb]);
  tr.dataset.name = r.name;
  tr.title = r.error || "";
  const td = document.createElement("td");
  for (const verb of ["start", "stop", "restart"]) {
    const b = document.createElement("button");
    b.textContent = verb;
    b.title = `${verb} ${r.name}`;
    b.dataset.command = `${verb} ${r.name}`;
    b.onclick = () => send({ type: "sheriff", command: `${verb} ${r.name}` });
    td.appendChild(b);
  }
  tr.appendChild(td);
  return tr;
}

// The record button shows what the logger's procman row says, never what the page last did.
function updateRecord() {
  const button = document.getElementById("record");
  const name = hello ? hello.logger_command : "logger";
  const row = processes.find((r) => r.name === name);
  const recording = row && row.state === "running";
  button.disabled = !row || !hello || !hello.authorized || mode !== "live";
  button.textContent = !row ? "no logger" : recording ? "stop recording" : "start recording";
  button.className = recording ? "on" : "";
  button.dataset.command = row ? `${recording ? "stop" : "start"} ${name}` : "";
  stats.record = button.textContent;
}
document.getElementById("record").onclick = (e) => { if (e.target.dataset.command) send({ type: "sheriff", command: e.target.dataset.command }); };

// ---- plots ------------------------------------------------------------------------------

const plotPalette = ["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"];
const plotWindowS = 30;

function fillChannelChoice(rows) {
  const select = document.getElementById("plot-channel");
  const chosen = select.value;
  const names = rows.filter((r) => r.type).map((r) => r.channel).sort();
  if (names.join() === [...select.options].slice(1).map((o) => o.value).join()) return;
  select.innerHTML = '<option value="">channel</option>';
  for (const n of names) select.add(new Option(n, n, false, n === chosen));
}
document.getElementById("plot-channel").onchange = (e) => { if (e.target.value) send({ type: "fields", channel: e.target.value }); };

function onFields(f) {
  if (f.channel !== document.getElementById("plot-channel").value) return;
  const select = document.getElementById("plot-field");
  select.innerHTML = '<option value="">field</option>';
  for (const p of f.paths) select.add(new Option(p, p));
  document.getElementById("plot-path").placeholder = f.arrays.length ? `or e.g. ${f.arrays[0]}` : "or a path";
}

function addSeries(channel, path) {
  const key = `${channel} ${path}`;
  if (!series.has(key)) series.set(key, { channel, path, ts: [], vs: [], color: plotPalette[series.size % plotPalette.length] });
  send({ type: "plot_add", channel, path });
  saveSeries();
}
function saveSeries() {
  localStorage.setItem("cairn-plots", JSON.stringify([...series.values()].map((s) => [s.channel, s.path])));
  updatePlotLegend();
}
for (const [channel, path] of JSON.parse(localStorage.getItem("cairn-plots") || "[]")) {
  series.set(`${channel} ${path}`, { channel, path, ts: [], vs: [], color: plotPalette[series.size % plotPalette.length] });
}
document.getElementById("plot-add").onclick = () => {
  const channel = document.getElementById("plot-channel").value;
  const path = document.getElementById("plot-path").value.trim() || document.getElementById("plot-field").value;
  if (channel && path) addSeries(channel, path);
};

function resubscribePlots() { for (const s of series.values()) send({ type: "plot_add", channel: s.channel, path: s.path }); }

// A series kept from before (a reload, live or another log) whose channel has not been seen
// here: it waits for the channel quietly instead of raising an error.
function plotWaits(text) {
  const m = /^plot (\S+?)\.(\S+): no message of a cairn type/.exec(text);
  const s = m && series.get(`${m[1]} ${m[2]}`);
  if (!s) return false;
  s.waiting = true;
  return true;
}
function retryWaitingPlots(rows) {
  for (const s of series.values()) {
    if (s.waiting && rows.some((r) => r.channel === s.channel && r.type)) {
      s.waiting = false;
      send({ type: "plot_add", channel: s.channel, path: s.path });
    }
  }
}

function onPlot(f) {
  for (const s of f.series) {
    const mine = series.get(`${s.channel} ${s.path}`);
    if (!mine) continue;
    const ts = doubles(s.ts), vs = doubles(s.vs);
    for (let i = 0; i < ts.length; i++) { mine.ts.push(ts[i]); mine.vs.push(vs[i]); }
    // A seek back or a new log: keep the samples in time order.
    const last = mine.ts.length - 1;
    if (last > 0 && mine.ts[last] < mine.ts[last - ts.length]) { mine.ts = Array.from(ts); mine.vs = Array.from(vs); }
    while (mine.ts.length && mine.ts[0] < mine.ts[mine.ts.length - 1] - plotWindowS) { mine.ts.shift(); mine.vs.shift(); }
  }
}

function updatePlotLegend() {
  const box = document.getElementById("plot-legend");
  box.innerHTML = "";
  for (const [key, s] of series) {
    const span = document.createElement("span");
    span.title = "click to remove";
    span.dataset.series = key;
    span.innerHTML = `<span class="swatch" style="background:${s.color}"></span>`;
    span.append(`${s.channel}.${s.path} ✕`);
    span.onclick = () => { series.delete(key); send({ type: "plot_remove", channel: s.channel, path: s.path }); saveSeries(); };
    box.appendChild(span);
  }
}

// Round tick steps: 1, 2 or 5 times a power of ten, about `count` of them over the span.
function ticks(lo, hi, count) {
  const raw = (hi - lo) / count;
  const power = Math.pow(10, Math.floor(Math.log10(raw)));
  const step = [1, 2, 5, 10].map((m) => m * power).find((s) => s >= raw) || raw;
  const out = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step) out.push(Math.abs(v) < 1e-12 ? 0 : v);
  return out;
}

// Value over time, the last plotWindowS seconds, axes in seconds before the newest sample.
function drawPlot() {
  const plot = document.getElementById("plot");
  const g = plot.getContext("2d");
  const W = plot.width, H = plot.height, L = 52, R = 8, T = 8, B = 24;
  g.clearRect(0, 0, W, H);
  let tmax = -Infinity, vmin = Infinity, vmax = -Infinity, points = 0;
  for (const s of series.values()) {
    for (let i = 0; i < s.ts.length; i++) { tmax = Math.max(tmax, s.ts[i]); vmin = Math.min(vmin, s.vs[i]); vmax = Math.max(vmax, s.vs[i]); }
    points += s.ts.length;
  }
  stats.plot = { series: series.size, points, axes: false };
  g.strokeStyle = "#888";
  g.strokeRect(L, T, W - L - R, H - T - B);
  g.fillStyle = "#555";
  g.font = "10px sans-serif";
  if (!points) {
    g.fillText(series.size ? "waiting for samples…" : "pick a channel and a field, then add", L + 10, T + 20);
    return;
  }
  if (vmax - vmin < 1e-9) { vmin -= 0.5; vmax += 0.5; }
  const pad = 0.05 * (vmax - vmin);
  vmin -= pad; vmax += pad;
  const t0 = tmax - plotWindowS;
  const X = (t) => L + ((t - t0) / plotWindowS) * (W - L - R);
  const Y = (v) => H - B - ((v - vmin) / (vmax - vmin)) * (H - T - B);
  g.textAlign = "right";
  for (const v of ticks(vmin, vmax, 5)) {
    g.strokeStyle = "#eee";
    g.beginPath(); g.moveTo(L, Y(v)); g.lineTo(W - R, Y(v)); g.stroke();
    g.fillText(Number(v.toPrecision(4)).toString(), L - 4, Y(v) + 3);
  }
  g.textAlign = "center";
  for (const d of ticks(-plotWindowS, 0, 6)) {
    g.strokeStyle = "#eee";
    g.beginPath(); g.moveTo(X(tmax + d), T); g.lineTo(X(tmax + d), H - B); g.stroke();
    g.fillText(`${d}`, X(tmax + d), H - B + 12);
  }
  g.fillText("t − newest [s]", (L + W) / 2, H - 2);
  g.textAlign = "left";
  for (const s of series.values()) {
    g.strokeStyle = s.color;
    g.lineWidth = 1.5;
    g.beginPath();
    s.ts.forEach((t, i) => (i ? g.lineTo(X(t), Y(s.vs[i])) : g.moveTo(X(t), Y(s.vs[i]))));
    g.stroke();
  }
  g.lineWidth = 1;
  stats.plot = { series: series.size, points, axes: true, vmin, vmax };
}

// ---- playback ---------------------------------------------------------------------------

function onLogs(f) {
  const select = document.getElementById("log-list");
  select.innerHTML = `<option value="">— ${f.files.length} logs in ${f.dir} —</option>`;
  for (const file of f.files) {
    const name = file.path.split("/").pop();
    select.add(new Option(`${name} (${(file.bytes / 1e6).toFixed(1)} MB)`, file.path));
  }
  stats.logs = f.files.map((x) => x.path);
}

let seeking = false;
let playbackReady = false;
function onPlayback(f) {
  stats.playback = f;
  const ready = f.state !== "indexing" && f.state !== "error";
  if (ready && !playbackReady) resubscribePlots();  // the log's channels and types are known now
  playbackReady = ready;
  const text = f.state === "indexing" ? `indexing ${f.path}: ${(100 * f.progress).toFixed(0)} %`
             : f.state === "error" ? `error: ${f.error}`
             : `${f.path.split("/").pop()}: ${f.state}, ${f.played} of ${f.events} events at ${f.speed}×`;
  document.getElementById("playback-state").textContent = text;
  document.getElementById("position").textContent = `${f.position_s.toFixed(1)} / ${f.duration_s.toFixed(1)} s`;
  document.getElementById("play").textContent = f.state === "playing" ? "pause" : "play";
  const seek = document.getElementById("seek");
  seek.max = f.duration_s;
  if (!seeking) seek.value = f.position_s;
}

document.getElementById("log-refresh").onclick = () => send({ type: "logs" });
document.getElementById("log-open").onclick = () => {
  const path = document.getElementById("log-path").value.trim() || document.getElementById("log-list").value;
  if (path) { playbackReady = false; send({ type: "playback_open", path }); }
};
document.getElementById("play").onclick = (e) => send({ type: "playback", action: e.target.textContent === "pause" ? "pause" : "play" });
const seekInput = document.getElementById("seek");
seekInput.oninput = () => { seeking = true; };
seekInput.onchange = () => { seeking = false; send({ type: "playback", action: "seek", value: Number(seekInput.value) }); };
document.getElementById("speed").onchange = (e) => send({ type: "playback", action: "speed", value: Number(e.target.value) });
document.getElementById("live").onclick = () => send({ type: "playback", action: "close" });

// ---- map interaction --------------------------------------------------------------------

// Drag pans; a click sends a goal; a drag with the goal (or initial pose) tool, or with
// shift held, sets a goal with the drag's heading.
const tool = () => document.querySelector('input[name="tool"]:checked').value;
let drag = null;
canvas.addEventListener("mousedown", (e) => {
  if (e.button !== 0) return;
  const heading = e.shiftKey || tool() !== "pan";
  drag = { x: e.offsetX, y: e.offsetY, cx: view.cx, cy: view.cy, moved: false, heading, to: null,
           kind: tool() === "initial_pose" ? "initial_pose" : "goal" };
});
canvas.addEventListener("mousemove", (e) => {
  if (!drag) return;
  const dx = e.offsetX - drag.x, dy = e.offsetY - drag.y;
  if (Math.abs(dx) + Math.abs(dy) > 4) drag.moved = true;
  if (drag.heading) { drag.to = [e.offsetX, e.offsetY]; return; }
  view.cx = drag.cx - dx / view.scale;
  view.cy = drag.cy + dy / view.scale;
});
canvas.addEventListener("mouseup", (e) => {
  if (!drag) return;
  const [x, y] = toWorld(drag.x, drag.y);
  if (!drag.moved || drag.heading) {
    const request = { type: drag.kind, x_m: x, y_m: y };
    if (drag.moved) {
      const [tx, ty] = toWorld(e.offsetX, e.offsetY);
      request.yaw_rad = Math.atan2(ty - y, tx - x);
    } else if (drag.kind === "initial_pose") {
      request.yaw_rad = 0;
    }
    send(request);
    if (drag.kind === "goal") stats.goals++;
    stats.lastRequest = request;
  }
  drag = null;
});
canvas.addEventListener("mouseleave", () => { drag = null; });
canvas.addEventListener("wheel", (e) => {
  e.preventDefault();
  view.scale = Math.min(400, Math.max(2, view.scale * (e.deltaY < 0 ? 1.15 : 1 / 1.15)));
}, { passive: false });

function drawDragPreview() {
  if (!drag || !drag.heading || !drag.to) return;
  const [x, y] = toWorld(drag.x, drag.y);
  const [tx, ty] = toWorld(drag.to[0], drag.to[1]);
  arrow(x, y, Math.atan2(ty - y, tx - x), Math.hypot(tx - x, ty - y), drag.kind === "goal" ? colors.goal : "#333", 2);
}

// ---- teleop: held = drive, released = stop (the server stops a page that goes silent) ----

let drive = null;  // { forward, turn } while held
let driveTimer = null;
function startDrive(forward, turn) {
  drive = { forward, turn };
  send({ type: "teleop", forward, turn });
  if (!driveTimer) driveTimer = setInterval(() => { if (drive) send({ type: "teleop", ...drive }); }, 50);
}
function stopDrive() {
  if (!drive && !driveTimer) return;
  drive = null;
  clearInterval(driveTimer);
  driveTimer = null;
  send({ type: "teleop", forward: 0, turn: 0 });
}
for (const b of document.querySelectorAll("#teleop button")) {
  const [forward, turn] = b.dataset.drive.split(",").map(Number);
  b.addEventListener("pointerdown", () => (forward || turn ? startDrive(forward, turn) : stopDrive()));
  b.addEventListener("pointerup", stopDrive);
  b.addEventListener("pointerleave", stopDrive);
}
const keys = new Set();
const keyDrive = () => ({ forward: (keys.has("ArrowUp") ? 1 : 0) - (keys.has("ArrowDown") ? 1 : 0),
                          turn: (keys.has("ArrowLeft") ? 1 : 0) - (keys.has("ArrowRight") ? 1 : 0) });
window.addEventListener("keydown", (e) => {
  if (!e.key.startsWith("Arrow") || e.target.tagName === "INPUT" || e.target.tagName === "SELECT") return;
  if (!hello || !hello.authorized || mode !== "live") return;
  e.preventDefault();
  keys.add(e.key);
  const d = keyDrive();
  if (d.forward || d.turn) startDrive(d.forward, d.turn); else stopDrive();
});
window.addEventListener("keyup", (e) => {
  if (!keys.delete(e.key)) return;
  const d = keyDrive();
  if (d.forward || d.turn) startDrive(d.forward, d.turn); else stopDrive();
});
window.addEventListener("blur", () => { keys.clear(); stopDrive(); });

buildLayers();
updatePlotLegend();
setInterval(() => { updateLegend(); drawPlot(); }, 250);
connect();
requestAnimationFrame(draw);
