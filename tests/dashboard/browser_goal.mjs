// A goal clicked on the map of the full deployment, as a user would: waits for the map and
// the robot, drags the goal tool from 1.5 m ahead of the robot to set a heading 90 degrees
// left of its own, and waits until the page has drawn the goal and the planned path and
// the planner says it reached the goal. Prints the goal request the page sent.
//   node browser_goal.mjs URL SHOT.png
import { createRequire } from "module";
const require = createRequire(import.meta.url);
const { chromium } = require(process.env.PLAYWRIGHT_CORE || "playwright-core");

const [url, shot] = process.argv.slice(2);
const fail = (message) => { console.error(`FAIL: ${message}`); process.exit(1); };
const browser = await chromium.launch({
  executablePath: "/usr/bin/chromium",
  args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"],
});
const until = (page, what, fn, arg, timeout) =>
  page.waitForFunction(fn, arg, { timeout, polling: 100 }).catch(async () =>
    fail(`${what}; planner: ${JSON.stringify(await page.evaluate(() => window.cairnStats.planner))}, ` +
         `drawn: ${JSON.stringify(await page.evaluate(() => window.cairnStats.drawn))}`));

try {
  const page = await (await browser.newContext({ viewport: { width: 1280, height: 800 } })).newPage();
  page.on("pageerror", (e) => fail(`page error: ${e.message}`));
  for (let attempt = 0; ; attempt++) {  // the deployment may still be starting
    try { await page.goto(url); break; } catch (e) {
      if (attempt > 300) fail(`no dashboard at ${url}: ${e.message}`);
      await page.waitForTimeout(200);
    }
  }
  // Connected, a map drawn, the robot placed on it, and a planner that reports.
  await until(page, "no map, robot or planner", () => window.cairnStats.connection === "connected" &&
              window.cairnStats.drawn.map > 0 && window.cairnPlaced("POSE_MAP") && window.cairnStats.planner, null, 90000);
  // Pan and zoom as a user would to put the robot in the middle (the view fits the first,
  // small map), then the screen points of the goal and of its heading from the robot's
  // pose where the page draws it; both must be on the map, not under a panel.
  const [from, to, hit] = await page.evaluate(() => {
    const p = window.cairnPlaced("POSE_MAP");
    view.cx = p.x;
    view.cy = p.y;
    view.scale = Math.min(view.scale, 100);
    const gx = p.x + 1.5 * Math.cos(p.yaw), gy = p.y + 1.5 * Math.sin(p.yaw);
    const heading = p.yaw + Math.PI / 2;
    const r = canvas.getBoundingClientRect();
    const at = (x, y) => { const [sx, sy] = toScreen(x, y); return [r.left + sx, r.top + sy]; };
    const a = at(gx, gy), b = at(gx + 0.6 * Math.cos(heading), gy + 0.6 * Math.sin(heading));
    return [a, b, [a, b].every(([x, y]) => document.elementFromPoint(x, y) === canvas)];
  });
  if (!hit) fail(`the goal's points ${JSON.stringify([from, to])} are not on the map canvas`);
  await page.check('input[name="tool"][value="goal"]');
  // A click before the mapper's first MAP reached the planner is refused as no_map, and the
  // page says so on the map: click again, as a user would.
  for (let attempt = 0; ; attempt++) {
    const before = await page.evaluate(() => ({ ...window.cairnStats.planner }));
    await page.mouse.move(from[0], from[1]);
    await page.mouse.down();
    await page.mouse.move((from[0] + to[0]) / 2, (from[1] + to[1]) / 2, { steps: 4 });
    await page.mouse.move(to[0], to[1], { steps: 4 });
    await page.mouse.up();
    const request = await page.evaluate(() => window.cairnStats.lastRequest);
    if (!request || request.type !== "goal" || request.yaw_rad === undefined) fail(`goal request ${JSON.stringify(request)}`);
    console.log(`goal request ${JSON.stringify(request)}`);
    await until(page, "the planner did not answer the goal", (b) => {
      const p = window.cairnStats.planner;
      return p.goals_accepted > b.goals_accepted || p.goals_rejected > b.goals_rejected;
    }, before, 20000);
    const planner = await page.evaluate(() => window.cairnStats.planner);
    if (planner.goals_accepted > before.goals_accepted) break;
    if (planner.plan_status !== "no_map" || attempt >= 20) fail(`goal refused: ${JSON.stringify(planner)}`);
    await page.waitForTimeout(1000);
  }
  await until(page, "the goal was not drawn", () => window.cairnStats.drawn.goal === 1, null, 20000);
  await until(page, "no path drawn", () => window.cairnStats.drawn.path > 0, null, 30000);
  await until(page, "the planner did not reach the goal",
              () => ["reached", "failed", "rejected"].includes((window.cairnStats.planner || {}).state), null, 90000);
  const planner = await page.evaluate(() => window.cairnStats.planner);
  if (shot) await page.screenshot({ path: shot });
  if (planner.state !== "reached") fail(`planner ${JSON.stringify(planner)}`);
  console.log("reached");
  await browser.close();
} catch (e) {
  fail(e.stack || e.message);
}
