// @ts-check
// Evidence for <quatlab-slerp>, for a person to look at: screenshots of each widget on the
// slerp page (light, dark, 320 px) and main-thread milliseconds per animation frame.
//   node web/scripts/slerp-evidence.mjs [base URL]      (with `npx vite web/site` running)
// Writes test-results/screenshots/slerp-<n>-<variant>.png (not committed) and prints the timing.
import { chromium } from 'playwright-core';
import { CHROMIUM_ARGS, chromiumPath, screenshotWidgets } from './chromium.mjs';

const [base = 'http://localhost:5173'] = process.argv.slice(2);
const browser = await chromium.launch({ executablePath: chromiumPath(), args: CHROMIUM_ARGS });
await screenshotWidgets(browser, { url: `${base}/slerp.html`, selector: 'quatlab-slerp', prefix: 'slerp' });

// Frame time: the sum of requestAnimationFrame callback time in each frame (the element's
// tick and the shared renderer's draw and copy), over ~120 frames of one playing widget.
{
  const page = await browser.newPage({ viewport: { width: 1100, height: 900 } });
  await page.addInitScript(() => {
    const raf = window.requestAnimationFrame.bind(window);
    /** @type {Map<number, number>} frame time → ms */
    const frames = new Map();
    /** @type {Map<string, number>} */
    const parts = new Map(); // callback name → total ms (the element's #step, the renderer's flush)
    window.__frameWork = frames;
    window.__frameParts = parts;
    window.requestAnimationFrame = (callback) =>
      raf((now) => {
        const t0 = performance.now();
        callback(now);
        const ms = performance.now() - t0;
        frames.set(now, (frames.get(now) ?? 0) + ms);
        parts.set(callback.name || '?', (parts.get(callback.name || '?') ?? 0) + ms);
      });
  });
  await page.goto(`${base}/slerp.html`, { waitUntil: 'networkidle' });
  for (const [label, index] of /** @type {const} */ ([['slerp only (small turn)', 0], ['compare mode (half turn)', 1]])) {
    const result = await page.evaluate(async (index) => {
      const els = /** @type {NodeListOf<HTMLElement & { play(): void, pause(): void }>} */ (document.querySelectorAll('quatlab-slerp'));
      for (const el of els) el.pause();
      const el = els[index];
      el.scrollIntoView({ block: 'center' });
      await new Promise((r) => setTimeout(r, 300));
      el.setAttribute('loop', '');
      window.__frameWork.clear();
      window.__frameParts.clear();
      el.play();
      await new Promise((resolve) => {
        const wait = () => (window.__frameWork.size >= 125 ? resolve(undefined) : setTimeout(wait, 50));
        wait();
      });
      el.pause();
      const ms = [...window.__frameWork.values()].slice(5, 125).sort((a, b) => a - b);
      const mean = ms.reduce((s, x) => s + x, 0) / ms.length;
      const n = window.__frameWork.size;
      const parts = [...window.__frameParts].map(([k, v]) => `${k} ${(v / n).toFixed(2)}`).join(', ');
      return { frames: ms.length, mean, p95: ms[Math.floor(ms.length * 0.95)], max: ms[ms.length - 1], parts };
    }, index);
    console.log(`${label}: ${result.frames} frames, mean ${result.mean.toFixed(2)} ms, p95 ${result.p95.toFixed(2)} ms, max ${result.max.toFixed(2)} ms (mean ms per frame by callback: ${result.parts})`);
  }
  await page.close();
}
await browser.close();
