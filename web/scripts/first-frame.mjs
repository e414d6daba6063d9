// @ts-check
// Time from navigation to the first rendered frame of one <quatlab-rotation>, in headless
// Chromium, on a plain page that loads dist/quatlab-embed.js (the course author's two lines).
//   node web/scripts/first-frame.mjs [runs] [script]   (script: quatlab-embed.js, or
//   embed-parts/quatlab-embed.js for the embed in parts; a path inside dist/)
// "Rendered" means the widget's canvas holds drawn pixels and its derivation is in the page.
// Beside it, in the same run (page loads taken in turn, so both see the same load): the
// floor, three.js alone drawing the same kinds of object into a canvas of the widget's size
// (three-alone.mjs, bundled and minified here as the embed is), with no quatlab, KaTeX or wasm.
// A measurement to report, not a test: it prints the medians, the spread and their ratio.
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { bundle } from './bundle.mjs';
import { CHROMIUM_ARGS, chromiumPath } from './chromium.mjs';

const runs = Number(process.argv[2] ?? 7);
const script = process.argv[3] ?? 'quatlab-embed.js';
const here = path.dirname(fileURLToPath(import.meta.url));
const dist = path.resolve(here, '../../dist');
if (!fs.existsSync(path.join(dist, script))) throw new Error(`dist/${script} is missing: run \`npm run build\` first`);
const floorScript = await bundle(path.join(here, 'three-alone.mjs'));

const PAGE = `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>first frame</title><link rel="icon" href="data:,">
<script type="module" src="${script}"></script></head><body>
<quatlab-rotation axis="0 0 1" angle="90deg" vector="1 0 0"></quatlab-rotation>
</body></html>`;
// The widget's canvas is 470 × 352 CSS px in this viewport.
const FLOOR_PAGE = `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>three.js alone</title><link rel="icon" href="data:,">
<script type="module" src="/three-alone.js"></script></head><body>
<canvas style="width: 470px; height: 352px"></canvas>
</body></html>`;
/** @type {Record<string, string>} */
const TYPES = { '.js': 'text/javascript', '.wasm': 'application/wasm', '.html': 'text/html', '.woff2': 'font/woff2' };
const server = http.createServer((req, res) => {
  // A server's request always has its url (only a client's response lacks it).
  const url = new URL(/** @type {string} */ (req.url), 'http://localhost');
  if (url.pathname === '/') return res.writeHead(200, { 'content-type': 'text/html' }).end(PAGE);
  if (url.pathname === '/three-alone') return res.writeHead(200, { 'content-type': 'text/html' }).end(FLOOR_PAGE);
  if (url.pathname === '/three-alone.js') return res.writeHead(200, { 'content-type': 'text/javascript' }).end(floorScript);
  const file = path.join(dist, path.normalize(url.pathname));
  if (!file.startsWith(dist) || !fs.existsSync(file)) return res.writeHead(404).end();
  res.writeHead(200, { 'content-type': TYPES[path.extname(file)] ?? 'application/octet-stream' }).end(fs.readFileSync(file));
});
await /** @type {Promise<void>} */ (new Promise((resolve) => server.listen(0, '127.0.0.1', resolve)));
// Listening on a TCP port, so the address is an AddressInfo (a string only for a pipe).
const origin = `http://127.0.0.1:${/** @type {import('node:net').AddressInfo} */ (server.address()).port}`;

const browser = await chromium.launch({ executablePath: chromiumPath(), args: CHROMIUM_ARGS });
// Polls every animation frame from the first script on, and notes when the canvas first has pixels.
// On the floor page (no widget) the canvas is the page's own, and there are no steps to wait for.
const probe = () => {
  const tick = () => {
    const widget = document.querySelector('quatlab-rotation');
    const canvas = widget ? widget.shadowRoot?.querySelector('canvas') : document.querySelector('canvas');
    const steps = widget ? (widget.shadowRoot?.querySelectorAll('[data-step]').length ?? 0) : 1;
    if (canvas && canvas.width > 1 && steps > 0) {
      // The element shows the shared renderer's frames in a 2D canvas (elements/shared/renderer.ts).
      const data = /** @type {CanvasRenderingContext2D} */ (canvas.getContext('2d')).getImageData(0, 0, canvas.width, canvas.height).data;
      if (data.some((v, i) => i % 4 === 3 && v > 0)) return void (window.firstFrame = performance.now());
    }
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
};

/**
 * One cold load of `url`: ms from navigation to its first rendered frame.
 * @param {string} url
 */
async function load(url) {
  const page = await browser.newPage({ viewport: { width: 1100, height: 900 } });
  /** @type {string[]} */
  const problems = [];
  page.on('console', (m) => m.type() === 'error' && problems.push(m.text()));
  page.on('pageerror', (e) => problems.push(String(e)));
  page.on('request', (r) => !r.url().startsWith(origin) && !r.url().startsWith('data:') && problems.push(`request off the origin: ${r.url()}`));
  await page.addInitScript(probe);
  await page.goto(url, { waitUntil: 'load' });
  await page.waitForFunction(() => window.firstFrame !== undefined, null, { timeout: 30000 });
  // Set by now: waitForFunction saw it.
  const time = await page.evaluate(() => /** @type {number} */ (window.firstFrame));
  if (problems.length) throw new Error(problems.join('\n'));
  await page.close();
  return time;
}

/** @type {number[]} ms from navigation */
const times = [];
/** @type {number[]} */
const floor = [];
for (let i = 0; i < runs; i++) {
  times.push(await load(origin));
  floor.push(await load(`${origin}/three-alone`));
}
await browser.close();
server.close();
/** @param {number[]} list */
const median = (list) => [...list].sort((a, b) => a - b)[list.length >> 1];
/** @param {number[]} list */
const spread = (list) => `median ${median(list).toFixed(0)} ms, min ${Math.min(...list).toFixed(0)} ms, max ${Math.max(...list).toFixed(0)} ms`;
console.log(`navigation → first rendered frame, headless Chromium, SwiftShader WebGL, ${runs} cold page loads each, in turn:`);
console.log(`  one widget (${script}):  ${spread(times)}`);
console.log(`  three.js alone, the same kinds of object:  ${spread(floor)}`);
console.log(`  widget ÷ three.js alone: ${(median(times) / median(floor)).toFixed(2)}`);
