// @ts-check
// Screenshots of the views changed for issue 18 (the half-angle view's colours, the hypersphere
// at phone width, a rotation with hide="steps legend inputs", a refused attribute), light and
// dark, for a person to look at.
//   node web/scripts/views-evidence.mjs [base URL]      (with `npx vite web/site` running)
// Writes test-results/screenshots/views-<name>-<variant>.png (not committed).
import { mkdirSync } from 'node:fs';
import { chromium } from 'playwright-core';
import { CHROMIUM_ARGS, chromiumPath } from './chromium.mjs';

const [base = 'http://localhost:5173'] = process.argv.slice(2);
const out = new URL('../../test-results/screenshots/', import.meta.url);
mkdirSync(out, { recursive: true });

// A page of the site, and either its n-th widget or one added to it.
const shots = [
  { name: 'half-angle', page: 'half-angle.html', selector: 'quatlab-rotation', index: 0, widths: [1100, 375] },
  { name: 'half-angle-non-unit', page: 'half-angle.html', html: '<quatlab-rotation mode="half-angle" quaternion="2 0 0 2" vector="1 0 1"></quatlab-rotation>', widths: [1100] },
  { name: 'hypersphere-slerp', page: 'hypersphere.html', selector: 'quatlab-hypersphere', index: 0, widths: [1100, 375] },
  { name: 'hypersphere-right', page: 'hypersphere.html', selector: 'quatlab-hypersphere', index: 2, widths: [375] },
  { name: 'hypersphere-double-cover', page: 'hypersphere.html', selector: 'quatlab-hypersphere', index: 3, widths: [1100, 375] },
  { name: 'rotation-hidden-parts', page: 'rotation.html', html: '<quatlab-rotation hide="steps legend inputs" axis="0 0 1" angle="90deg" vector="1 0 0"></quatlab-rotation>', widths: [1100] },
  { name: 'slerp-hidden-formula', page: 'slerp.html', html: '<quatlab-slerp hide="formula legend inputs" to="axis 0 0 1 angle 120deg" u="0.4"></quatlab-slerp>', widths: [1100] },
  { name: 'rotation-refused-angle', page: 'rotation.html', html: '<quatlab-rotation axis="0 0 1" angle="45Â°" vector="1 0 0"></quatlab-rotation>', widths: [1100] },
];

const browser = await chromium.launch({ executablePath: chromiumPath(), args: CHROMIUM_ARGS });
for (const shot of shots) {
  for (const colorScheme of /** @type {const} */ (['light', 'dark'])) {
    for (const width of shot.widths) {
      const tab = await browser.newPage({ colorScheme, viewport: { width, height: 900 }, reducedMotion: 'reduce' });
      /** @type {string[]} */
      const errors = [];
      tab.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
      tab.on('pageerror', (e) => errors.push(String(e)));
      await tab.goto(`${base}/${shot.page}`, { waitUntil: 'networkidle' });
      let widget;
      if (shot.html) {
        await tab.evaluate((html) => {
          const main = document.querySelector('main') ?? document.body;
          const holder = document.createElement('section');
          holder.id = 'evidence';
          holder.innerHTML = html;
          main.prepend(holder);
        }, shot.html);
        widget = tab.locator('#evidence > *').first();
      } else {
        widget = tab.locator(shot.selector ?? '').nth(shot.index ?? 0);
      }
      await widget.scrollIntoViewIfNeeded();
      await tab.waitForTimeout(800);
      const size = await widget.evaluate((el) => {
        const canvas = el.shadowRoot?.querySelector('canvas');
        return { widget: Math.round(el.getBoundingClientRect().width), canvas: canvas ? Math.round(canvas.getBoundingClientRect().width) : 0 };
      });
      const file = `views-${shot.name}-${colorScheme}-${width}.png`;
      await widget.screenshot({ path: new URL(file, out).pathname });
      console.log(`${file}: widget ${size.widget} px, first canvas ${size.canvas} px${errors.length ? `; console errors: ${errors.join(' | ')}` : ''}`);
      await tab.close();
    }
  }
}
await browser.close();
