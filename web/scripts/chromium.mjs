// @ts-check
// The one Chromium every browser run here uses (vitest's chromium project, the packaging
// tests, the screenshot and timing scripts). Test tools cannot download browsers, so it is
// an installed one: $CHROMIUM_PATH if set (no silent fallback if it is wrong), else Debian's.
import fs from 'node:fs';

/** Flags that work headless as root in a container; WebGL2 renders through SwiftShader. */
export const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--disable-gpu',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--enable-unsafe-swiftshader',
];

/** The Chromium binary; throws, saying how to get one, when there is none. */
export function chromiumPath() {
  const path = process.env.CHROMIUM_PATH || '/usr/bin/chromium';
  if (fs.existsSync(path)) return path;
  throw new Error(
    `Chromium not found at ${path} (needed by the browser tests and scripts). Install it ` +
      '(Debian/Ubuntu: `apt-get install -y chromium`) or set CHROMIUM_PATH to a Chromium/Chrome binary.',
  );
}

/**
 * The looks the screenshot scripts take each page in: light, dark and a 320 px phone width.
 * @type {{ name: string, colorScheme: 'light' | 'dark', viewport: { width: number, height: number } }[]}
 */
export const SCREENSHOT_VARIANTS = [
  { name: 'light', colorScheme: 'light', viewport: { width: 1100, height: 900 } },
  { name: 'dark', colorScheme: 'dark', viewport: { width: 1100, height: 900 } },
  { name: 'narrow', colorScheme: 'light', viewport: { width: 320, height: 900 } },
];

/** Where the screenshot scripts write (test-results/screenshots/, not committed), made if missing. */
export function screenshotsFolder() {
  const out = new URL('../../test-results/screenshots/', import.meta.url);
  fs.mkdirSync(out, { recursive: true });
  return out;
}

/**
 * Screenshots each widget `selector` finds on `url`, in each of the {@link SCREENSHOT_VARIANTS}
 * (reduced motion), as `<prefix>-<n>-<variant>.png` in the {@link screenshotsFolder}; prints per
 * variant the widget count, the page's width (wider than the viewport: something does not fit)
 * and its console errors.
 * @param {import('playwright-core').Browser} browser
 * @param {{ url: string, selector: string, prefix: string, settleMs?: number }} options
 */
export async function screenshotWidgets(browser, { url, selector, prefix, settleMs = 400 }) {
  const out = screenshotsFolder();
  for (const v of SCREENSHOT_VARIANTS) {
    const page = await browser.newPage({ colorScheme: v.colorScheme, viewport: v.viewport, reducedMotion: 'reduce' });
    /** @type {string[]} */
    const errors = [];
    page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
    page.on('pageerror', (e) => errors.push(String(e)));
    await page.goto(url, { waitUntil: 'networkidle' });
    const widgets = page.locator(selector);
    const count = await widgets.count();
    for (let i = 0; i < count; i++) {
      const w = widgets.nth(i);
      await w.scrollIntoViewIfNeeded();
      await page.waitForTimeout(settleMs);
      await w.screenshot({ path: new URL(`${prefix}-${i + 1}-${v.name}.png`, out).pathname });
    }
    const width = await page.evaluate(() => document.documentElement.scrollWidth);
    console.log(`${prefix} ${v.name}: ${count} widgets, page ${width} px wide${errors.length ? `; console errors: ${errors.join(' | ')}` : ''}`);
    await page.close();
  }
}
