// @ts-check
// Evidence for a person to look at, as a lecturer and a student meet quatlab: the course
// kit's page opened from the disk (file://, after `npm run build`), a student's typo and a
// named mistake in <quatlab-exercise>, each as it is on the screen.
//   node web/scripts/student-evidence.mjs
// Writes test-results/screenshots/kit-*.png (not committed) and prints what the feedback says.
import { mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { unzipSync } from 'fflate';
import { chromium } from 'playwright-core';
import { CHROMIUM_ARGS, chromiumPath } from './chromium.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const out = path.join(ROOT, 'test-results/screenshots');
const unpacked = path.join(ROOT, 'test-results/course-kit');
mkdirSync(out, { recursive: true });
rmSync(unpacked, { recursive: true, force: true });
for (const [name, bytes] of Object.entries(unzipSync(readFileSync(path.join(ROOT, 'dist-site/quatlab-course-kit.zip'))))) {
  if (name.endsWith('/')) continue;
  mkdirSync(path.dirname(path.join(unpacked, name)), { recursive: true });
  writeFileSync(path.join(unpacked, name), bytes);
}
const kitPage = pathToFileURL(path.join(unpacked, 'quatlab-course-kit/course-page.html')).href;

const browser = await chromium.launch({ executablePath: chromiumPath(), args: CHROMIUM_ARGS });
const page = await browser.newPage({ viewport: { width: 1000, height: 900 } });
/** @type {string[]} */
const errors = [];
page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
page.on('pageerror', (e) => errors.push(String(e)));

// The lecturer's double-click: the template page from the disk, every widget computed.
await page.goto(kitPage);
await page.waitForFunction(() => /** @type {{ exercise?: unknown } | null} */ (document.querySelector('quatlab-exercise'))?.exercise, null, { timeout: 20_000 });
await page.waitForTimeout(1000);
await page.screenshot({ path: path.join(out, 'kit-page-top.png') });
await page.locator('quatlab-slerp').scrollIntoViewIfNeeded();
await page.waitForTimeout(1000);
await page.screenshot({ path: path.join(out, 'kit-page-slerp.png') });

/**
 * Types `text` into the first answer of `exercise`, presses Check and keeps what it shows.
 * @param {import('playwright-core').Locator} exercise
 * @param {string} text
 * @param {string} file
 */
async function answer(exercise, text, file) {
  await exercise.scrollIntoViewIfNeeded();
  await exercise.locator('input[type=text]').first().fill(text);
  await exercise.getByRole('button', { name: 'Check' }).click();
  await page.waitForTimeout(300);
  await exercise.screenshot({ path: path.join(out, file) });
  const said = await exercise.evaluate((e) => e.shadowRoot?.querySelector('.feedback')?.textContent ?? '');
  console.log(`${file}: ${JSON.stringify(text)} -> ${said}`);
}

// A typo in the kit page's own exercise (a rotated vector): two commas in a row.
await answer(page.locator('quatlab-exercise').first(), '(0, 1,, 0)', 'kit-typo.png');
// A named mistake: −90° about y turned the other way (seed 0 of axis-angle-to-quaternion).
await page.evaluate(() => {
  document.body.innerHTML = '<main style="max-width: 720px; margin: 1rem auto"><quatlab-exercise type="axis-angle-to-quaternion" seed="0"></quatlab-exercise></main>';
});
await page.waitForFunction(() => /** @type {{ exercise?: unknown } | null} */ (document.querySelector('quatlab-exercise'))?.exercise, null, { timeout: 20_000 });
await answer(page.locator('quatlab-exercise').first(), '0.7071 + 0.7071j', 'kit-mistake.png');

console.log(errors.length ? `console errors: ${errors.join(' | ')}` : 'no console errors');
await browser.close();
