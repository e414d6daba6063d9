// @ts-check
// Screenshots of <quatlab-exercise-set> for a person to look at: the set at its first exercise
// after a wrong answer, and its results, light and dark, at 1000 and 320 px wide; and whether
// anything is wider than the phone's screen.
//   node web/scripts/exercise-set-evidence.mjs      (after `node web/scripts/run.mjs build`: serves dist-site)
// Writes test-results/screenshots/set-<state>-<scheme>-<width>.png (not committed).
import { createReadStream, existsSync, mkdirSync, statSync } from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { CHROMIUM_ARGS, chromiumPath } from './chromium.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const site = path.join(ROOT, 'dist-site');
const out = path.join(ROOT, 'test-results/screenshots');
mkdirSync(out, { recursive: true });
/** @type {Record<string, string>} */
const TYPES = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.wasm': 'application/wasm', '.json': 'application/json', '.woff2': 'font/woff2' };
const server = http.createServer((req, res) => {
  const file = path.join(site, decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname));
  if (!file.startsWith(site) || !existsSync(file) || !statSync(file).isFile()) return void res.writeHead(404).end();
  res.writeHead(200, { 'content-type': TYPES[path.extname(file)] ?? 'application/octet-stream' });
  createReadStream(file).pipe(res);
});
await new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve(undefined)));
const address = server.address();
const base = `http://127.0.0.1:${typeof address === 'object' && address ? address.port : 0}`;

const browser = await chromium.launch({ executablePath: chromiumPath(), args: CHROMIUM_ARGS });
for (const colorScheme of /** @type {const} */ (['light', 'dark'])) {
  for (const width of [1000, 320]) {
    const tab = await browser.newPage({ colorScheme, viewport: { width, height: 900 }, reducedMotion: 'reduce' });
    /** @type {string[]} */
    const errors = [];
    tab.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
    tab.on('pageerror', (e) => errors.push(String(e)));
    await tab.goto(`${base}/exercise-set.html`, { waitUntil: 'networkidle' });
    await tab.evaluate(() => localStorage.clear());
    const set = tab.locator('quatlab-exercise-set').first();
    await tab.waitForFunction(() => /** @type {any} */ (document.querySelector('quatlab-exercise-set'))?.result, null, { timeout: 20_000 });
    await set.scrollIntoViewIfNeeded();
    // A wrong answer to the first exercise (a product of two quaternions): the factors swapped, q₂q₁.
    const exercise = set.locator('quatlab-exercise').first();
    const reversed = await exercise.evaluate((e) => {
      const given = /** @type {any} */ (e).exercise.given;
      const [a, b] = ['q1', 'q2'].map((name) => given.find((/** @type {any} */ g) => g.name === name).values);
      // q₂q₁ (Hamilton), the factors in the other order.
      const [w1, x1, y1, z1] = b;
      const [w2, x2, y2, z2] = a;
      const p = [w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2, w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2];
      return `${p[0]} + ${p[1]}i + ${p[2]}j + ${p[3]}k`;
    });
    await exercise.locator('input[type=text]').first().fill(reversed);
    await exercise.getByRole('button', { name: 'Check' }).click();
    await tab.waitForTimeout(400);
    const wide = () => tab.evaluate(() => ({ page: document.documentElement.scrollWidth, screen: document.documentElement.clientWidth }));
    const first = await wide();
    await set.screenshot({ path: path.join(out, `set-exercise-${colorScheme}-${width}.png`) });
    await set.getByRole('button', { name: 'See results' }).click();
    await tab.waitForTimeout(400);
    await set.screenshot({ path: path.join(out, `set-results-${colorScheme}-${width}.png`) });
    const results = await wide();
    const said = await set.evaluate((el) => el.shadowRoot?.querySelector('.summary')?.textContent?.replace(/\s+/g, ' ').trim());
    console.log(`${colorScheme} ${width}px: page ${first.page}/${results.page} px wide on a ${first.screen} px screen; results: ${said}${errors.length ? `; console errors: ${errors.join(' | ')}` : ''}`);
    await tab.close();
  }
}
await browser.close();
server.close();
