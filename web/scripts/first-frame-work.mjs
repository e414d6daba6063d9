// @ts-check
// What the page's main thread does until the first frame of one <quatlab-rotation> (the page
// of first-frame.mjs), from a Chromium trace: its CPU time by trace event, median of the runs.
// CPU time varies less than the wall-clock time on a machine shared with other work, and
// several builds are loaded in turn, so that they see the same load:
//   node web/scripts/first-frame-work.mjs [runs] [dist folder …]   (default: 5 runs of dist/)
// Events nest (a Layout inside a microtask), so the rows overlap; a measurement to report,
// not a test.
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { CHROMIUM_ARGS, chromiumPath } from './chromium.mjs';

const runs = Number(process.argv[2] ?? 5);
const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const folders = process.argv.length > 3 ? process.argv.slice(3).map((d) => path.resolve(d)) : [path.join(root, 'dist')];
for (const dist of folders) {
  if (!fs.existsSync(path.join(dist, 'quatlab-embed.js'))) throw new Error(`${dist}/quatlab-embed.js is missing: run \`npm run build\` first`);
}

const PAGE = `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>first frame</title><link rel="icon" href="data:,">
<script type="module" src="quatlab-embed.js"></script></head><body>
<quatlab-rotation axis="0 0 1" angle="90deg" vector="1 0 0"></quatlab-rotation>
</body></html>`;
/** @param {string} dist */
async function serve(dist) {
  const server = http.createServer((req, res) => {
    const url = new URL(/** @type {string} */ (req.url), 'http://localhost');
    if (url.pathname === '/') return res.writeHead(200, { 'content-type': 'text/html' }).end(PAGE);
    const file = path.join(dist, path.normalize(url.pathname));
    if (!file.startsWith(dist) || !fs.existsSync(file)) return res.writeHead(404).end();
    res.writeHead(200, { 'content-type': 'text/javascript' }).end(fs.readFileSync(file));
  });
  await /** @type {Promise<void>} */ (new Promise((resolve) => server.listen(0, '127.0.0.1', resolve)));
  return { server, origin: `http://127.0.0.1:${/** @type {import('node:net').AddressInfo} */ (server.address()).port}` };
}
const servers = await Promise.all(folders.map(serve));

// As first-frame.mjs: the canvas holds drawn pixels and the steps are in the page; a mark then.
const probe = () => {
  const tick = () => {
    const root = document.querySelector('quatlab-rotation')?.shadowRoot;
    const canvas = root?.querySelector('canvas');
    if (canvas && canvas.width > 1 && (root?.querySelectorAll('[data-step]').length ?? 0) > 0) {
      const data = /** @type {CanvasRenderingContext2D} */ (canvas.getContext('2d')).getImageData(0, 0, canvas.width, canvas.height).data;
      if (data.some((v, i) => i % 4 === 3 && v > 0)) return void (performance.mark('quatlab-first-frame'), (window.firstFrame = performance.now()));
    }
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
};

/** @typedef {{ name: string, ph: string, ts: number, tdur?: number, pid: number, tid: number, args?: { name?: string } }} TraceEvent */
const browser = await chromium.launch({ executablePath: chromiumPath(), args: CHROMIUM_ARGS });
/** @type {{ wall: number[], events: Map<string, number[]> }[]} per folder */
const results = folders.map(() => ({ wall: [], events: new Map() }));
for (let run = 0; run < runs; run++) {
  for (const [k, { origin }] of servers.entries()) {
    const page = await browser.newPage({ viewport: { width: 1100, height: 900 } });
    await page.addInitScript(probe);
    await browser.startTracing(page, { categories: ['toplevel', 'devtools.timeline', 'blink.user_timing', '__metadata'] });
    await page.goto(origin, { waitUntil: 'load' });
    await page.waitForFunction(() => window.firstFrame !== undefined, null, { timeout: 30000 });
    results[k].wall.push(await page.evaluate(() => /** @type {number} */ (window.firstFrame)));
    /** @type {TraceEvent[]} */
    const trace = JSON.parse((await browser.stopTracing()).toString()).traceEvents;
    await page.close();
    const main = trace.find((e) => e.ph === 'M' && e.name === 'thread_name' && e.args?.name === 'CrRendererMain');
    const end = trace.find((e) => e.name === 'quatlab-first-frame')?.ts ?? Infinity;
    /** @type {Map<string, number>} */
    const sums = new Map();
    for (const e of trace) {
      if (e.ph !== 'X' || e.pid !== main?.pid || e.tid !== main?.tid || e.ts > end || e.tdur === undefined) continue;
      // The scheduler's tasks hold all the rest, and not all of them are traced: no total.
      if (!e.name.includes('RunTask')) sums.set(e.name, (sums.get(e.name) ?? 0) + e.tdur / 1000);
    }
    for (const [name, ms] of sums) results[k].events.set(name, [...(results[k].events.get(name) ?? []), ms]);
  }
}
await browser.close();
for (const { server } of servers) server.close();

/** @param {number[]} xs @param {number} n how many runs (an event missing from a run counts 0) */
const median = (xs, n) => {
  const all = [...xs, ...Array(n - xs.length).fill(0)].sort((a, b) => a - b);
  return all[all.length >> 1];
};
console.log(`main-thread CPU ms until the first frame of one widget (headless Chromium, SwiftShader), median of ${runs} runs:`);
const names = [...new Set(results.flatMap((r) => [...r.events].filter(([, v]) => median(v, runs) >= 2).map(([n]) => n)))];
names.sort((a, b) => median(results[0].events.get(b) ?? [], runs) - median(results[0].events.get(a) ?? [], runs));
const width = Math.max(...names.map((n) => n.length), 24);
console.log(`${'event'.padEnd(width)} ${folders.map((f) => path.relative(process.cwd(), f).slice(-18).padStart(18)).join(' ')}`);
for (const name of names) console.log(`${name.padEnd(width)} ${results.map((r) => median(r.events.get(name) ?? [], runs).toFixed(0).padStart(18)).join(' ')}`);
console.log(`${'wall clock (first frame)'.padEnd(width)} ${results.map((r) => median(r.wall, runs).toFixed(0).padStart(18)).join(' ')}`);
