// @ts-check
// What a page fetches from the embed in parts (dist/embed-parts/), one page per element and
// one with every element: min+gzip (gzip -9) of each file the page asked for, as a server
// that compresses would send it, measured in headless Chromium once the element is ready.
// Then the floor every page with a 3D view carries whatever quatlab does: three.js alone
// drawing the same kinds of object (three-alone.mjs, bundled and minified as the embed is)
// and KaTeX's own minified release (JS and CSS), gzip -9 the same way.
//   node web/scripts/parts-size.mjs [--files]   (after `npm run build`; --files: each page's files)
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { bundle } from './bundle.mjs';
import { CHROMIUM_ARGS, chromiumPath } from './chromium.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const dir = path.join(root, 'dist/embed-parts');
if (!fs.existsSync(path.join(dir, 'quatlab-embed.js'))) throw new Error('dist/embed-parts/ is missing: run `npm run build` first');

// One page for each element, with what it shows first; and one with all of them.
/** @type {[string, string][]} */
const PAGES = [
  ['rotation', '<quatlab-rotation axis="0 0 1" angle="90deg" vector="1 0 0"></quatlab-rotation>'],
  ['slerp', '<quatlab-slerp></quatlab-slerp>'],
  ['exercise', '<quatlab-exercise type="multiply" seed="7"></quatlab-exercise>'],
  ['exercise-set', '<quatlab-exercise-set count="3" seed="7"></quatlab-exercise-set>'],
  ['hypersphere', '<quatlab-hypersphere></quatlab-hypersphere>'],
  ['euler', '<quatlab-euler></quatlab-euler>'],
];
PAGES.push(['every element', PAGES.map(([, html]) => html).join('\n')]);
/** @param {string} body */
const page = (body) => `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>parts</title><link rel="icon" href="data:,">
<script type="module" src="quatlab-embed.js"></script></head><body>${body}</body></html>`;

/** @type {Map<string, number>} file → gzip -9 bytes */
const gzipped = new Map();
/** @param {string} file */
const gz = (file) => gzipped.get(file) ?? gzipped.set(file, zlib.gzipSync(fs.readFileSync(file), { level: 9 }).length).get(file) ?? 0;

let current = '';
const TYPES = { '.js': 'text/javascript', '.html': 'text/html', '.woff2': 'font/woff2' };
const server = http.createServer((req, res) => {
  const url = new URL(/** @type {string} */ (req.url), 'http://localhost');
  if (url.pathname === '/') return res.writeHead(200, { 'content-type': 'text/html' }).end(page(current));
  const file = path.join(dir, path.normalize(url.pathname));
  if (!file.startsWith(dir) || !fs.existsSync(file)) return res.writeHead(404).end();
  res.writeHead(200, { 'content-type': TYPES[/** @type {'.js'} */ (path.extname(file))] ?? 'application/octet-stream' }).end(fs.readFileSync(file));
});
await /** @type {Promise<void>} */ (new Promise((resolve) => server.listen(0, '127.0.0.1', resolve)));
const origin = `http://127.0.0.1:${/** @type {import('node:net').AddressInfo} */ (server.address()).port}`;
const browser = await chromium.launch({ executablePath: chromiumPath(), args: CHROMIUM_ARGS });

/** @param {number} n */
const kb = (n) => `${(n / 1024).toFixed(1)} KB`;
console.log('embed in parts (dist/embed-parts/): what a page with one element fetches, min+gzip');
for (const [name, body] of PAGES) {
  current = body;
  const tab = await browser.newPage({ viewport: { width: 1100, height: 900 } });
  /** @type {Set<string>} */
  const files = new Set();
  tab.on('request', (r) => {
    if (r.url().startsWith(origin) && new URL(r.url()).pathname !== '/') files.add(path.join(dir, new URL(r.url()).pathname));
  });
  /** @type {string[]} */
  const problems = [];
  tab.on('pageerror', (e) => problems.push(String(e)));
  tab.on('console', (m) => m.type() === 'error' && problems.push(m.text()));
  await tab.goto(origin, { waitUntil: 'networkidle' });
  // Every element on the page defined and drawn (its shadow root has content), nothing more asked for.
  await tab.waitForFunction(() => [...document.body.children].every((el) => el.shadowRoot && el.shadowRoot.childElementCount > 0), null, { timeout: 60000 });
  await tab.waitForLoadState('networkidle');
  if (problems.length) throw new Error(`${name}: ${problems.join('\n')}`);
  const total = [...files].reduce((sum, f) => sum + gz(f), 0);
  const fonts = [...files].filter((f) => f.endsWith('.woff2')).reduce((sum, f) => sum + gz(f), 0);
  const wasm = [...files].filter((f) => /_bg-/.test(path.basename(f))).reduce((sum, f) => sum + gz(f), 0);
  console.log(`  ${name.padEnd(14)} ${kb(total).padStart(9)}  (${files.size} files; the .wasm ${kb(wasm)}, fonts ${kb(fonts)})`);
  if (process.argv.includes("--files")) for (const f of [...files].sort((a, b) => gz(b) - gz(a))) console.log(`      ${kb(gz(f)).padStart(9)} ${path.basename(f)}`);
  await tab.close();
}
const all = fs.readdirSync(dir).filter((f) => !f.endsWith('.map')).reduce((sum, f) => sum + gz(path.join(dir, f)), 0);
console.log(`  the whole folder (no source maps): ${kb(all)}`);
await browser.close();
server.close();
const three = zlib.gzipSync(await bundle(path.join(root, 'web/scripts/three-alone.mjs')), { level: 9 }).length;
const katex = gz(path.join(root, 'node_modules/katex/dist/katex.min.js')) + gz(path.join(root, 'node_modules/katex/dist/katex.min.css'));
console.log(`the floor: three.js alone with the same kinds of object ${kb(three)}; KaTeX (JS + CSS) ${kb(katex)}; together ${kb(three + katex)}, before any font, .wasm or quatlab code`);
