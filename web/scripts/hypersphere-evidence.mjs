// @ts-check
// Evidence for <quatlab-hypersphere> and the half-angle mode, for a person to look at:
// screenshots of each widget on their pages (light, dark, 320 px) and main-thread
// milliseconds per animation frame of each hypersphere mode.
//   node web/scripts/hypersphere-evidence.mjs [base URL]      (with `npx vite web/site` running)
// Writes test-results/screenshots/<page>-<n>-<variant>.png (not committed) and prints the timing.
import { chromium } from 'playwright-core';
import { CHROMIUM_ARGS, SCREENSHOT_VARIANTS as variants, chromiumPath, screenshotsFolder } from './chromium.mjs';

const [base = 'http://localhost:5173'] = process.argv.slice(2);
const out = screenshotsFolder();

const browser = await chromium.launch({ executablePath: chromiumPath(), args: CHROMIUM_ARGS });

for (const [page, selector] of [['hypersphere', 'quatlab-hypersphere'], ['half-angle', 'quatlab-rotation']]) {
  for (const v of variants) {
    const tab = await browser.newPage({ colorScheme: v.colorScheme, viewport: v.viewport, reducedMotion: 'reduce' });
    /** @type {string[]} */
    const errors = [];
    tab.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
    tab.on('pageerror', (e) => errors.push(String(e)));
    await tab.goto(`${base}/${page}.html`, { waitUntil: 'networkidle' });
    const widgets = tab.locator(selector);
    const count = await widgets.count();
    for (let i = 0; i < count; i++) {
      const w = widgets.nth(i);
      await w.scrollIntoViewIfNeeded();
      await tab.waitForTimeout(400);
      await w.screenshot({ path: new URL(`${page}-${i + 1}-${v.name}.png`, out).pathname });
    }
    console.log(`${page} ${v.name}: ${count} widgets${errors.length ? `; console errors: ${errors.join(' | ')}` : ''}`);
    await tab.close();
  }
}

// Frame time: requestAnimationFrame callback time per frame, split by callback: the
// element's frame loop (its own work: q, the moved curves, the marks, the readout) and the
// shared renderer's flush (three.js drawing both views and copying them), over ~120 frames.
{
  const page = await browser.newPage({ viewport: { width: 1100, height: 900 } });
  await page.addInitScript(() => {
    const raf = window.requestAnimationFrame.bind(window);
    window.__frames = new Map();
    window.__parts = new Map();
    window.requestAnimationFrame = (callback) =>
      raf((now) => {
        const t0 = performance.now();
        callback(now);
        const ms = performance.now() - t0;
        window.__frames.set(now, (window.__frames.get(now) ?? 0) + ms);
        const name = callback.name || '?';
        let times = window.__parts.get(name);
        if (!times) window.__parts.set(name, (times = []));
        times.push(ms);
      });
  });
  await page.goto(`${base}/hypersphere.html`, { waitUntil: 'networkidle' });
  for (const [label, index] of /** @type {const} */ ([['slerp', 0], ['left', 1], ['right', 2], ['double-cover', 3]])) {
    const result = await page.evaluate(async (index) => {
      const els = /** @type {(HTMLElement & { u: number, playing: boolean, play(): void, pause(): void })[]} */ ([...document.querySelectorAll('quatlab-hypersphere')]);
      for (const el of els) el.pause();
      const el = els[index];
      el.scrollIntoView({ block: 'center' });
      await new Promise((r) => setTimeout(r, 300));
      window.__frames.clear();
      window.__parts.clear();
      el.u = 0;
      el.play();
      await new Promise((resolve) => {
        const wait = () => (window.__frames.size >= 125 || !el.playing ? resolve(undefined) : setTimeout(wait, 50));
        wait();
      });
      el.pause();
      const ms = [...window.__frames.values()].slice(5, 125).sort((a, b) => a - b);
      const stats = (/** @type {number[]} */ xs) => {
        const s = xs.slice(5).sort((a, b) => a - b);
        return `mean ${(s.reduce((t, x) => t + x, 0) / s.length).toFixed(3)} ms, p95 ${s[Math.floor(s.length * 0.95)].toFixed(3)} ms`;
      };
      const parts = [...window.__parts].map(([k, v]) => `${k}: ${stats(v)}`).join('; ');
      return { frames: ms.length, total: stats(ms), parts };
    }, index);
    console.log(`${label}: ${result.frames} frames, whole frame ${result.total} (by callback: ${result.parts})`);
  }
  await page.close();
}
await browser.close();
