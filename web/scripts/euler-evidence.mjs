// @ts-check
// Evidence for <quatlab-euler>, for a person to look at: screenshots of each widget on its
// page (light, dark, 320 px), and the page's console errors.
//   node web/scripts/euler-evidence.mjs [base URL]      (with `npx vite web/site` running)
// Writes test-results/screenshots/euler-<n>-<variant>.png (not committed).
import { mkdirSync } from 'node:fs';
import { chromium } from 'playwright-core';
import { CHROMIUM_ARGS, chromiumPath } from './chromium.mjs';

const [base = 'http://localhost:5173'] = process.argv.slice(2);
const out = new URL('../../test-results/screenshots/', import.meta.url);
mkdirSync(out, { recursive: true });

const browser = await chromium.launch({ executablePath: chromiumPath(), args: CHROMIUM_ARGS });
const variants = [
  { name: 'light', colorScheme: /** @type {const} */ ('light'), viewport: { width: 1100, height: 900 } },
  { name: 'dark', colorScheme: /** @type {const} */ ('dark'), viewport: { width: 1100, height: 900 } },
  { name: 'narrow', colorScheme: /** @type {const} */ ('light'), viewport: { width: 320, height: 900 } },
];
for (const v of variants) {
  const tab = await browser.newPage({ colorScheme: v.colorScheme, viewport: v.viewport, reducedMotion: 'reduce' });
  /** @type {string[]} */
  const errors = [];
  tab.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  tab.on('pageerror', (e) => errors.push(String(e)));
  await tab.goto(`${base}/euler.html`, { waitUntil: 'networkidle' });
  const widgets = tab.locator('quatlab-euler, quatlab-exercise');
  const count = await widgets.count();
  for (let i = 0; i < count; i++) {
    const w = widgets.nth(i);
    await w.scrollIntoViewIfNeeded();
    await tab.waitForTimeout(500);
    await w.screenshot({ path: new URL(`euler-${i + 1}-${v.name}.png`, out).pathname });
  }
  const width = await tab.evaluate(() => document.documentElement.scrollWidth);
  console.log(`euler ${v.name}: ${count} widgets, page ${width} px wide${errors.length ? `; console errors: ${errors.join(' | ')}` : ''}`);
  await tab.close();
}
await browser.close();
