// Drives the dashboard in Debian's Chromium: five pages at once must each get scans,
// the map's tiles and a live channel table; a click sends a goal, and a map update
// that changes one tile sends exactly one tile.
//   node browser_check.mjs URL SCREENSHOT.png
import { createRequire } from "module";
const require = createRequire(import.meta.url);
const { chromium } = require(process.env.PLAYWRIGHT_CORE || "playwright-core");

const [url, screenshot] = process.argv.slice(2);
const fail = (message) => { console.error(`FAIL: ${message}`); process.exit(1); };
const browser = await chromium.launch({
  executablePath: "/usr/bin/chromium",
  args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"],
});
try {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const pages = [];
  for (let i = 0; i < 5; i++) {
    const page = await context.newPage();
    page.on("pageerror", (e) => fail(`page error: ${e.message}`));
    // The dashboard may still be starting: retry until it answers.
    for (let attempt = 0; ; attempt++) {
      try { await page.goto(url); break; } catch (e) {
        if (attempt > 100) fail(`no dashboard at ${url}: ${e.message}`);
        await page.waitForTimeout(200);
      }
    }
    pages.push(page);
  }
  const stats = (page) => page.evaluate(() => window.cairnStats);
  for (const [i, page] of pages.entries()) {
    await page.waitForFunction(() => window.cairnStats.scans >= 10 && window.cairnStats.tiles >= 12, null, { timeout: 20000 })
      .catch(() => fail(`page ${i} got no scans or tiles`));
    await page.waitForFunction(() => window.cairnStats.channels.some((r) => r.channel === "LIDAR_SCAN" && r.hz > 7 && r.hz < 13),
                               null, { timeout: 10000 })
      .catch(async () => fail(`page ${i}: LIDAR_SCAN not near 10 Hz: ${JSON.stringify((await stats(page)).channels)}`));
  }
  const before = await stats(pages[0]);
  if (before.tiles !== 12) fail(`expected 12 tiles for a 200x150 map, got ${before.tiles}`);
  const rows = await pages[0].locator("#channels tbody tr").count();
  if (rows < 5) fail(`channel table has ${rows} rows`);
  // A click (no drag) on the map sends a goal; the test then updates one tile.
  await pages[0].mouse.click(400, 300);
  await pages[0].waitForFunction(() => window.cairnStats.tiles >= 13, null, { timeout: 15000 })
    .catch(() => fail("the map update never arrived"));
  await pages[0].waitForTimeout(500);  // would a second, spurious tile follow?
  const after = await stats(pages[0]);
  if (after.tiles !== 13) fail(`one changed tile should send one tile, got ${after.tiles - before.tiles}`);
  // The map canvas is drawn: many pixels differ from the background.
  const drawn = await pages[0].evaluate(() => {
    const c = document.getElementById("map");
    const data = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < data.length; i += 4) if (data[i] !== 0x8c || data[i + 1] !== 0x8c || data[i + 2] !== 0x8c) n++;
    return n;
  });
  if (drawn < 1000) fail(`only ${drawn} pixels drawn on the map canvas`);
  // A process button goes through the sheriff: restarting the simulator gives it a new pid.
  await pages[0].waitForFunction(() => window.cairnStats.processes.some((r) => r.name === "sim" && r.state === "running"),
                                 null, { timeout: 15000 }).catch(() => fail("the process table never showed sim running"));
  const pidBefore = (await stats(pages[0])).processes.find((r) => r.name === "sim").pid;
  await pages[0].click('button[data-command="restart sim"]');
  await pages[0].waitForFunction((pid) => window.cairnStats.processes.some((r) => r.name === "sim" && r.state === "running" && r.pid !== pid),
                                 pidBefore, { timeout: 20000 }).catch(() => fail("restart sim did not give a new pid"));
  await pages[0].screenshot({ path: screenshot });
  console.log(JSON.stringify({ pages: pages.length, scans: after.scans, frames: after.frames, tiles: after.tiles, drawn }));
} finally {
  await browser.close();
}
