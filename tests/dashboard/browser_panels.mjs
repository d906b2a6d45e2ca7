// Drives the dashboard's panels in Debian's Chromium: a page without its msgpack script
// says so instead of "connected"; layers toggle what is drawn; a plot of ODOM_ESTIMATE's
// speed has axes and the published values; the record button follows the logger's row
// across a reload; a drag sets a goal with a heading and the planner's refusal is written
// on the map; an arrow key drives until released; a log plays back, seeks to its middle and puts the robot where the log says.
//   node browser_panels.mjs URL PLAYBACK.lcmlog LIVE.png PLAYBACK.png
import { createRequire } from "module";
const require = createRequire(import.meta.url);
const { chromium } = require(process.env.PLAYWRIGHT_CORE || "playwright-core");

const [url, playbackLog, liveShot, playbackShot] = process.argv.slice(2);
const fail = (message) => { console.error(`FAIL: ${message}`); process.exit(1); };
const browser = await chromium.launch({
  executablePath: "/usr/bin/chromium",
  args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"],
});
const until = (page, what, fn, arg, timeout = 20000) =>
  page.waitForFunction(fn, arg, { timeout }).catch(async () =>
    fail(`${what}; stats: ${JSON.stringify(await page.evaluate(() => ({ ...window.cairnStats, channels: undefined, processes: undefined })))}`));
async function open(page, target) {
  for (let attempt = 0; ; attempt++) {  // the dashboard may still be starting
    try { await page.goto(target); return; } catch (e) {
      if (attempt > 150) fail(`no dashboard at ${target}: ${e.message}`);
      await page.waitForTimeout(200);
    }
  }
}
// Pixels of one colour on the map canvas.
const pixels = (page, rgb) => page.evaluate((rgb) => {
  const c = document.getElementById("map");
  const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
  let n = 0;
  for (let i = 0; i < d.length; i += 4) if (d[i] === rgb[0] && d[i + 1] === rgb[1] && d[i + 2] === rgb[2]) n++;
  return n;
}, rgb);
const frame = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

try {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  // 1. Without its msgpack script the page shows an error where "connected" would be.
  const broken = await context.newPage();
  await broken.route("**/vendor/msgpack.min.js", (route) => route.abort());
  await open(broken, url);
  await until(broken, "a page without msgpack did not say so", () => window.cairnStats.connection.startsWith("page error"));
  const brokenText = await broken.textContent("#connection");
  if (brokenText.includes("connected")) fail(`the broken page says ${brokenText}`);
  await broken.close();

  const page = await context.newPage();
  page.on("pageerror", (e) => fail(`page error: ${e.message}`));
  await open(page, url);
  await until(page, "no scans drawn", () => window.cairnStats.connection === "connected" && window.cairnStats.drawn.scan > 20);
  // 2. Layers: the scan's colour is on the canvas only while its layer is on.
  const scanRgb = [0xe6, 0x55, 0x0d];
  await frame(page);
  if ((await pixels(page, scanRgb)) < 20) fail("scan layer on, but no scan pixels");
  await page.uncheck('input[data-layer="scan"]');
  await until(page, "scan layer off still draws", () => window.cairnStats.drawn.scan === 0);
  await frame(page);
  if ((await pixels(page, scanRgb)) !== 0) fail("scan layer off, scan pixels remain");
  await page.uncheck('input[data-layer="map"]');
  await until(page, "map layer off still draws", () => window.cairnStats.drawn.map === 0);
  await page.check('input[data-layer="map"]');
  await page.check('input[data-layer="scan"]');
  await until(page, "layers back on", () => window.cairnStats.drawn.scan > 20 && window.cairnStats.drawn.map > 0);
  const legend = await page.evaluate(() => window.cairnStats.legend.join("\n"));
  for (const word of ["map:", "lidar scan", "ground truth"]) if (!legend.includes(word)) fail(`legend lacks ${word}: ${legend}`);
  // 3. A plot of ODOM_ESTIMATE.vx_mps, picked as a user would.
  await until(page, "ODOM_ESTIMATE not offered for plotting",
              () => [...document.querySelectorAll("#plot-channel option")].some((o) => o.value === "ODOM_ESTIMATE"));
  await page.selectOption("#plot-channel", "ODOM_ESTIMATE");
  await until(page, "no vx_mps field offered", () => [...document.querySelectorAll("#plot-field option")].some((o) => o.value === "vx_mps"));
  await page.selectOption("#plot-field", "vx_mps");
  await page.click("#plot-add");
  // The speed swings between 0.2 and 0.8 m/s: the axis spans a good part of that, and no more.
  await until(page, "the plot got no samples", () => window.cairnStats.plot.points >= 10 && window.cairnStats.plot.axes &&
                                                      window.cairnStats.plot.vmax - window.cairnStats.plot.vmin > 0.3);
  const plot = await page.evaluate(() => window.cairnStats.plot);
  if (!(plot.vmin > 0.1 && plot.vmax < 0.9)) fail(`plot range ${plot.vmin}..${plot.vmax}`);
  if (!(await page.textContent("#plot-legend")).includes("ODOM_ESTIMATE.vx_mps")) fail("plot legend lacks the series");
  // 4. The record button says what the logger's row says, also after a reload.
  await until(page, "the logger runs but the button does not say so", () => window.cairnStats.record === "stop recording");
  await page.reload();
  await until(page, "after a reload the button forgot the logger runs", () => window.cairnStats.record === "stop recording");
  await page.click("#record");
  await until(page, "stopping the logger did not reach the button", () => window.cairnStats.record === "start recording");
  await page.click("#record");
  await until(page, "starting the logger did not reach the button", () => window.cairnStats.record === "stop recording");
  // 5. A drag with the goal tool: a goal heading right; the planner's refusal on the map.
  await page.check('input[name="tool"][value="goal"]');
  await page.mouse.move(400, 300);
  await page.mouse.down();
  await page.mouse.move(430, 302, { steps: 4 });
  await page.mouse.move(460, 304, { steps: 4 });
  await page.mouse.up();
  const request = await page.evaluate(() => window.cairnStats.lastRequest);
  if (!request || request.type !== "goal" || Math.abs(request.yaw_rad) > 0.3) fail(`goal request ${JSON.stringify(request)}`);
  await until(page, "the goal was not drawn", () => window.cairnStats.drawn.goal === 1);
  await until(page, "the refusal is not on the map", () => (window.cairnStats.refusal || "").includes("goal_in_collision"));
  await page.check('input[name="tool"][value="pan"]');
  // 6. Teleop: an arrow key held drives, released stops (the test checks CMD_VEL).
  await page.evaluate(() => document.activeElement.blur());  // keys to the page, not the tool's radio button
  await page.keyboard.down("ArrowUp");
  await page.waitForTimeout(500);
  await page.keyboard.up("ArrowUp");
  await page.waitForTimeout(1500);  // a few plot samples more for the picture
  await page.screenshot({ path: liveShot });
  // 7. Playback: open, seek to the middle; the robot is where the log says, truth on it.
  await page.fill("#log-path", playbackLog);
  await page.click("#log-open");
  await until(page, "the log did not open", () => window.cairnStats.mode === "playback" && window.cairnStats.playback &&
                                                   window.cairnStats.playback.state === "paused");
  await page.evaluate(() => { const s = document.getElementById("seek"); s.value = 10; s.dispatchEvent(new Event("change")); });
  await until(page, "the seek did not move the robot", () => {
    const p = window.cairnStats.poses.POSE_MAP;
    return p && Math.abs(p.x - 10) < 0.05 && Math.abs(window.cairnStats.playback.position_s - 10) < 0.05;
  });
  // The alignment of truth to the map comes in a frame of its own after the poses: wait for it
  // (on a loaded machine it can be a moment behind the robot's pose).
  await until(page, "the legend does not say how truth is placed",
              () => window.cairnStats.legend.join("\n").includes("aligned to map by the first pose"));
  const truth = await page.evaluate(() => ({ raw: window.cairnStats.poses.GROUND_TRUTH, placed: window.cairnPlaced("GROUND_TRUTH") }));
  if (!truth.raw || Math.abs(truth.raw.x - 17) > 0.05) fail(`ground truth in the log's world frame: ${JSON.stringify(truth.raw)}`);
  if (Math.abs(truth.placed.x - 10) > 0.05 || Math.abs(truth.placed.y - 1) > 0.05) fail(`ground truth not aligned: ${JSON.stringify(truth.placed)}`);
  // The plot follows the log too.
  await until(page, "POSE_MAP not offered for plotting in playback",
              () => [...document.querySelectorAll("#plot-channel option")].some((o) => o.value === "POSE_MAP"));
  await page.selectOption("#plot-channel", "POSE_MAP");
  await until(page, "no x_m field offered", () => [...document.querySelectorAll("#plot-field option")].some((o) => o.value === "x_m"));
  await page.selectOption("#plot-field", "x_m");
  await page.click("#plot-add");
  await page.selectOption("#speed", "5");
  await page.click("#play");
  await until(page, "playback does not play", () => window.cairnStats.playback.state === "playing" && window.cairnStats.poses.POSE_MAP.x > 13);
  const logPlot = await page.evaluate(() => window.cairnStats.plot);
  if (!(logPlot.axes && logPlot.vmax > 12 && logPlot.vmax < 20)) fail(`the plot of the log's POSE_MAP.x_m: ${JSON.stringify(logPlot)}`);
  await page.click("#play");
  await until(page, "playback does not pause", () => window.cairnStats.playback.state === "paused");
  await page.screenshot({ path: playbackShot });
  await page.click("#live");
  await until(page, "back to live", () => window.cairnStats.mode === "live" && window.cairnStats.drawn.scan > 20);
  console.log(JSON.stringify({ plot, truth, record: "ok" }));
} finally {
  await browser.close();
}
