// @ts-check
// Screenshots of pages for a person to look at: light, dark and a 320 px phone width.
//   node web/scripts/screenshots.mjs [base URL] [page paths…]
// Writes test-results/screenshots/<page>-<variant>.png (not committed).
import { chromium } from 'playwright-core';
import { CHROMIUM_ARGS, SCREENSHOT_VARIANTS as variants, chromiumPath, screenshotsFolder } from './chromium.mjs';

const [base = 'http://localhost:5173', ...paths] = process.argv.slice(2);
const pages = paths.length ? paths : ['/'];
const out = screenshotsFolder();

const browser = await chromium.launch({ executablePath: chromiumPath(), args: CHROMIUM_ARGS });
for (const path of pages) {
  for (const v of variants) {
    const page = await browser.newPage({ colorScheme: v.colorScheme, viewport: v.viewport });
    /** @type {string[]} */
    const errors = [];
    page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
    page.on('pageerror', (e) => errors.push(String(e)));
    await page.goto(base + path, { waitUntil: 'networkidle' });
    await page.waitForTimeout(500);
    const name = `${path.replace(/[^a-z0-9]+/gi, '_').replace(/^_|_$/g, '') || 'index'}-${v.name}.png`;
    await page.screenshot({ path: new URL(name, out).pathname, fullPage: true });
    console.log(`${name}${errors.length ? `  console errors: ${errors.join(' | ')}` : ''}`);
    await page.close();
  }
}
await browser.close();
