// cairn dashboard page: msgpack frames from /ws, drawn on a canvas; clicks become goals.
"use strict";

const poseColors = { POSE_MAP: "#d62728", POSE_ODOM: "#1f77b4", GROUND_TRUTH: "#2ca02c", POSE_LOCALIZED: "#9467bd" };
const pathColors = { TRAJECTORY: "#d62728", PATH: "#ff7f0e" };
const state = { mapInfo: null, tiles: new Map(), scan: null, poses: {}, paths: {}, cpu: {}, nis: {} };
// Counters for tests and for the curious (window.cairnStats in the console).
const stats = (window.cairnStats = { frames: 0, scans: 0, tiles: 0, goals: 0, channels: [], processes: [] });

const canvas = document.getElementById("map");
const ctx = canvas.getContext("2d");
const view = { scale: 20, cx: 15, cy: 13 };  // pixels per metre, world point at the centre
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

function connect() {
  socket = new WebSocket(`ws://${location.host}/ws` + (token ? `?token=${encodeURIComponent(token)}` : ""));
  socket.binaryType = "arraybuffer";
  socket.onopen = () => setConnection(true);
  socket.onclose = () => { setConnection(false); setTimeout(connect, 1000); };
  socket.onmessage = (event) => onFrame(MessagePack.decode(new Uint8Array(event.data)));
}

function setConnection(ok) {
  const el = document.getElementById("connection");
  el.textContent = ok ? "connected" : "disconnected";
  el.className = ok ? "good" : "bad";
}

function send(request) {
  if (socket && socket.readyState === WebSocket.OPEN) socket.send(JSON.stringify(request));
}

const floats = (bytes) => new Float32Array(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength));

function onFrame(f) {
  stats.frames++;
  switch (f.t) {
    case "scan": state.scan = { ranges: floats(f.ranges), angles: floats(f.angles), max: f.range_max_m }; stats.scans++; break;
    case "pose": state.poses[f.channel] = f; break;
    case "path": state.paths[f.channel] = { xs: floats(f.xs), ys: floats(f.ys) }; break;
    case "map_info": state.mapInfo = f; state.tiles.clear(); break;
    case "tile": state.tiles.set(`${f.tx}:${f.ty}`, tileImage(f)); stats.tiles++; break;
    case "channels": stats.channels = f.rows; fillTable("channels", f.rows, channelRow); break;
    case "processes": stats.processes = f.rows; recordCpu(f.rows); fillTable("processes", f.rows, processRow); break;
    case "status": fillTable("status", f.rows, statusRow); break;
    case "fusion": onFusion(f); break;
    case "slam":
      document.getElementById("slam").textContent =
        `${f.algorithm}: ${f.scans} scans, ${f.nodes} nodes, ${f.submaps} submaps, ${f.loop_closures} loop closures, ` +
        `${f.optimizations} optimisations, local SLAM p99 ${f.latency_p99_ms.toFixed(1)} ms`;
      break;
  }
}

function tileImage(f) {
  const image = new ImageData(f.w, f.h);
  for (let y = 0; y < f.h; y++) {
    for (let x = 0; x < f.w; x++) {
      const v = (f.cells[y * f.w + x] << 24) >> 24;  // int8
      const shade = v < 0 ? 176 : Math.round(255 - 2.55 * v);
      const i = ((f.h - 1 - y) * f.w + x) * 4;  // grid rows go up, image rows go down
      image.data[i] = image.data[i + 1] = image.data[i + 2] = shade;
      image.data[i + 3] = 255;
    }
  }
  const tile = document.createElement("canvas");
  tile.width = f.w;
  tile.height = f.h;
  tile.getContext("2d").putImageData(image, 0, 0);
  return { canvas: tile, tx: f.tx, ty: f.ty, w: f.w, h: f.h };
}

// World (x right, y up) to canvas pixels and back.
const toScreen = (x, y) => [canvas.width / 2 + (x - view.cx) * view.scale, canvas.height / 2 - (y - view.cy) * view.scale];
const toWorld = (px, py) => [view.cx + (px - canvas.width / 2) / view.scale, view.cy - (py - canvas.height / 2) / view.scale];

function draw() {
  canvas.width = canvas.clientWidth;
  canvas.height = canvas.clientHeight;
  ctx.fillStyle = "#8c8c8c";
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  drawMap();
  for (const [channel, path] of Object.entries(state.paths)) drawPath(path, pathColors[channel] || "#555");
  drawScan();
  for (const [channel, pose] of Object.entries(state.poses)) drawRobot(pose, poseColors[channel] || "#000");
  requestAnimationFrame(draw);
}

function drawMap() {
  const m = state.mapInfo;
  if (!m) return;
  ctx.imageSmoothingEnabled = false;
  for (const tile of state.tiles.values()) {
    const x0 = m.origin_x + tile.tx * m.tile * m.resolution;
    const y1 = m.origin_y + (tile.ty * m.tile + tile.h) * m.resolution;
    const [px, py] = toScreen(x0, y1);
    ctx.drawImage(tile.canvas, px, py, tile.w * m.resolution * view.scale, tile.h * m.resolution * view.scale);
  }
}

function drawPath(path, color) {
  ctx.strokeStyle = color;
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  for (let i = 0; i < path.xs.length; i++) {
    const [px, py] = toScreen(path.xs[i], path.ys[i]);
    if (i === 0) ctx.moveTo(px, py); else ctx.lineTo(px, py);
  }
  ctx.stroke();
}

function drawScan() {
  const pose = state.poses.POSE_MAP || state.poses.GROUND_TRUTH || state.poses.POSE_ODOM;
  if (!state.scan || !pose) return;
  ctx.fillStyle = "#e6550d";
  const { ranges, angles, max } = state.scan;
  for (let i = 0; i < ranges.length; i++) {
    const r = ranges[i];
    if (!(r > 0 && r <= max)) continue;
    const a = pose.yaw + angles[i];
    const [px, py] = toScreen(pose.x + r * Math.cos(a), pose.y + r * Math.sin(a));
    ctx.fillRect(px - 1, py - 1, 2.5, 2.5);
  }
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
}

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
  const tr = cells(document.createElement("tr"), [r.channel, r.count, r.hz, r.kBps, r.age_s]);
  tr.dataset.channel = r.channel;
  if (r.age_s > 2) tr.className = "stale";
  return tr;
}

function statusRow(r) {
  return cells(document.createElement("tr"), [r.name, r.state, Math.round(r.uptime_s), r.dropped, r.errors]);
}

function processRow(r) {
  const tr = cells(document.createElement("tr"), [r.name, r.host, r.state, r.pid, r.restarts, r.cpu, r.rss_mb]);
  tr.title = r.error || "";
  const td = document.createElement("td");
  for (const verb of ["start", "stop", "restart"]) {
    const b = document.createElement("button");
    b.textContent = verb;
    b.dataset.command = `${verb} ${r.name}`;
    b.onclick = () => send({ type: "sheriff", command: `${verb} ${r.name}` });
    td.appendChild(b);
  }
  tr.appendChild(td);
  return tr;
}

function onFusion(f) {
  fillTable("fusion", f.inputs, (r) => cells(document.createElement("tr"), [r.input, r.fused, r.rejected, r.nis_per_dof]));
  for (const r of f.inputs) (state.nis[r.input] = state.nis[r.input] || []).push(r.nis_per_dof);
  plotSeries("nis", state.nis, 5);
}

// Sparklines of the last 120 values of each series, scaled to max.
function plotSeries(id, seriesByName, max) {
  const plot = document.getElementById(id);
  const g = plot.getContext("2d");
  g.clearRect(0, 0, plot.width, plot.height);
  let hue = 0;
  for (const series of Object.values(seriesByName)) {
    if (series.length > 120) series.shift();
    g.strokeStyle = `hsl(${hue}, 70%, 45%)`;
    hue += 67;
    g.beginPath();
    series.forEach((v, i) => g.lineTo((i / 120) * plot.width, plot.height - (Math.min(v, max) / max) * plot.height));
    g.stroke();
  }
}

function recordCpu(rows) {
  for (const r of rows) (state.cpu[r.name] = state.cpu[r.name] || []).push(r.cpu);
  plotSeries("cpu", state.cpu, 100);
}

// Pan with a drag, zoom with the wheel, a click without a drag sends a goal.
let drag = null;
canvas.addEventListener("mousedown", (e) => { drag = { x: e.offsetX, y: e.offsetY, cx: view.cx, cy: view.cy, moved: false }; });
canvas.addEventListener("mousemove", (e) => {
  if (!drag) return;
  const dx = e.offsetX - drag.x, dy = e.offsetY - drag.y;
  if (Math.abs(dx) + Math.abs(dy) > 4) drag.moved = true;
  view.cx = drag.cx - dx / view.scale;
  view.cy = drag.cy + dy / view.scale;
});
canvas.addEventListener("mouseup", (e) => {
  if (drag && !drag.moved) {
    const [x, y] = toWorld(e.offsetX, e.offsetY);
    send({ type: "goal", x_m: x, y_m: y });
    stats.goals++;
  }
  drag = null;
});
canvas.addEventListener("wheel", (e) => {
  e.preventDefault();
  view.scale = Math.min(400, Math.max(2, view.scale * (e.deltaY < 0 ? 1.15 : 1 / 1.15)));
}, { passive: false });

let recording = false;
document.getElementById("record").onclick = (e) => {
  recording = !recording;
  send({ type: "sheriff", command: `${recording ? "start" : "stop"} logger` });
  e.target.textContent = recording ? "stop recording" : "start recording";
};

connect();
requestAnimationFrame(draw);
